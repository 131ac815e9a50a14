# Texts of the kind disturbance (exgen/kinds/disturbance.py): see exgen/kinds/kit/text.py
description:
  pt: 'Distúrbios com P, PI, PD e PID em K0/(Ts + 1): y_ss para degraus em r, d_u, d_y, d_n, distúrbios rejeitados, efeito de um K_P grande'
  en: 'Disturbances with P, PI, PD and PID on K0/(Ts + 1): y_ss for steps in r, d_u, d_y, d_n, rejected disturbances, effect of a large K_P'
questions:
  y_ss:
    pt: 'saída em regime permanente y_ss'
    en: 'steady-state output y_ss'
  tf_r:
    pt: 'Y/R'
    en: 'Y/R'
  tf_du:
    pt: 'Y/D_u'
    en: 'Y/D_u'
  tf_dy:
    pt: 'Y/D_y'
    en: 'Y/D_y'
  tf_dn:
    pt: 'Y/D_n'
    en: 'Y/D_n'
  characteristic:
    pt: 'polinômio característico de malha fechada'
    en: 'closed-loop characteristic polynomial'
  rejects_du:
    pt: 'd_u é rejeitado? (sim/não)'
    en: 'is d_u rejected? (yes/no)'
  rejects_dy:
    pt: 'd_y é rejeitado? (sim/não)'
    en: 'is d_y rejected? (yes/no)'
  rejects_dn:
    pt: 'd_n é rejeitado? (sim/não)'
    en: 'is d_n rejected? (yes/no)'
  rejected:
    pt: 'quais distúrbios são rejeitados (escolha)'
    en: 'which disturbances are rejected (choice)'
  large_gain:
    pt: 'limite de y_ss para K_P → ∞'
    en: 'limit of y_ss as K_P → ∞'
  large_gain_approx:
    pt: 'aproximação de y_ss para K_P grande (termos dominantes)'
    en: 'approximation of y_ss for a large K_P (leading terms)'
context:
  plant:
    pt: 'LaTeX da planta P(s)'
    en: 'LaTeX of the plant P(s)'
  controller:
    pt: 'LaTeX de K(s)'
    en: 'LaTeX of K(s)'
  controller_name:
    pt: 'nome do controlador'
    en: 'name of the controller'
  action:
    pt: 'sigla: P, PI, PD ou PID'
    en: 'acronym: P, PI, PD or PID'
  gains:
    pt: 'LaTeX dos ganhos numéricos'
    en: 'LaTeX of the numeric gains'
  amplitudes:
    pt: 'LaTeX das amplitudes numéricas dos degraus'
    en: 'LaTeX of the numeric step amplitudes'
  KP:
    pt: 'LaTeX de K_P'
    en: 'LaTeX of K_P'
  KI:
    pt: 'LaTeX de K_I'
    en: 'LaTeX of K_I'
  KD:
    pt: 'LaTeX de K_D'
    en: 'LaTeX of K_D'
  r:
    pt: 'LaTeX de r'
    en: 'LaTeX of r'
  du:
    pt: 'LaTeX de d_u'
    en: 'LaTeX of d_u'
  dy:
    pt: 'LaTeX de d_y'
    en: 'LaTeX of d_y'
  dn:
    pt: 'LaTeX de d_n'
    en: 'LaTeX of d_n'
controller_names:
  P:
    pt: 'proporcional (P)'
    en: 'proportional (P)'
  PI:
    pt: 'PI'
    en: 'PI'
  PD:
    pt: 'PD'
    en: 'PD'
  PID:
    pt: 'PID'
    en: 'PID'
disturbances:
  du:
    pt: 'o distúrbio de carga $d_u$ (na entrada da planta)'
    en: 'the load disturbance $d_u$ (at the plant input)'
  dy:
    pt: 'o distúrbio na saída $d_y$'
    en: 'the output disturbance $d_y$'
  dn:
    pt: 'o ruído de medição $d_n$ (no sensor)'
    en: 'the measurement noise $d_n$ (at the sensor)'
options:
  none:
    pt: 'nenhum'
    en: 'none'
  du:
    pt: 'só d_u'
    en: 'only d_u'
  dy:
    pt: 'só d_y'
    en: 'only d_y'
  du_dy:
    pt: 'd_u e d_y'
    en: 'd_u and d_y'
  dn:
    pt: 'só d_n'
    en: 'only d_n'
  all:
    pt: 'd_u, d_y e d_n'
    en: 'd_u, d_y and d_n'
ask:
  y_ss:
    prompt:
      pt: 'Supondo degraus de amplitudes $r$, $d_u$, $d_y$ e $d_n$, qual é a saída em regime permanente $y_{ss}$?'
      en: 'For steps of amplitudes $r$, $d_u$, $d_y$ and $d_n$, what is the steady-state output $y_{ss}$?'
    prompt_assuming_stable:
      pt: 'Supondo degraus de amplitudes $r$, $d_u$, $d_y$ e $d_n$, qual é a saída em regime permanente $y_{ss}$ (supondo a malha estável)?'
      en: 'For steps of amplitudes $r$, $d_u$, $d_y$ and $d_n$, what is the steady-state output $y_{ss}$ (assuming a stable loop)?'
    mistakes:
      y-equals-r:
        integral:
          pt: 'A saída não segue $r$ exatamente: o ruído $d_n$ entra como a referência ($y_{ss} = r - d_n$).'
          en: 'The output does not follow $r$ exactly: the noise $d_n$ enters like the reference ($y_{ss} = r - d_n$).'
        proportional:
          pt: 'A saída não segue $r$ exatamente: sem integrador, $y_{ss}$ depende dos ganhos e dos distúrbios.'
          en: 'The output does not follow $r$ exactly: without an integrator, $y_{ss}$ depends on the gains and the disturbances.'
        plant:
          pt: 'A saída não segue $r$ exatamente: o polo da planta em $s = 0$ rejeita $d_y$, mas $d_u$ entra antes dele e só é atenuado, e $d_n$ entra como a referência.'
          en: 'The output does not follow $r$ exactly: the plant''s pole at $s = 0$ rejects $d_y$, but $d_u$ enters before it and is only attenuated, and $d_n$ enters like the reference.'
      large-gain-limit:
        proportional:
          pt: '$r - d_n$ é só o limite para $K_P \to \infty$; com $K_P$ finito, $d_u$ e $d_y$ são apenas atenuados.'
          en: '$r - d_n$ is only the limit as $K_P \to \infty$; with a finite $K_P$, $d_u$ and $d_y$ are only attenuated.'
        plant:
          pt: '$r - d_n$ é só o limite para $K_P \to \infty$; com $K_P$ finito, $d_u$ é apenas atenuado (ganho estático $1/K_P$).'
          en: '$r - d_n$ is only the limit as $K_P \to \infty$; with a finite $K_P$, $d_u$ is only attenuated (static gain $1/K_P$).'
      pd-rejects-du:
        pt: 'O PD não rejeita o distúrbio de carga: em regime $K_D s \to 0$ e o PD age como um P; só um integrador no controlador rejeita $d_u$.'
        en: 'The PD does not reject the load disturbance: in steady state $K_D s \to 0$ and the PD acts as a P; only an integrator in the controller rejects $d_u$.'
      reference-only:
        pt: 'Faltam os distúrbios: some as contribuições de $d_u$, $d_y$ e $d_n$ (superposição).'
        en: 'The disturbances are missing: add the contributions of $d_u$, $d_y$ and $d_n$ (superposition).'
      dn-sign:
        pt: 'Sinal de $d_n$: o ruído entra com sinal negativo, $E = R - Y - D_n$.'
        en: 'Sign of $d_n$: the noise enters with a minus sign, $E = R - Y - D_n$.'
  tf:
    prompt:
      pt: 'Qual é a função de transferência $Y(s)/{{label}}(s)$?'
      en: 'What is the transfer function $Y(s)/{{label}}(s)$?'
    mistakes:
      dn-sign:
        pt: 'Sinal: $Y/D_n = -PK/(1 + PK)$.'
        en: 'Sign: $Y/D_n = -PK/(1 + PK)$.'
      du-as-r:
        pt: 'Essa é $Y/R = PK/(1 + PK)$; $D_u$ entra antes da planta: $Y/D_u = P/(1 + PK)$.'
        en: 'That is $Y/R = PK/(1 + PK)$; $D_u$ enters before the plant: $Y/D_u = P/(1 + PK)$.'
      dy-as-du:
        pt: 'Essa é $Y/D_u$; $D_y$ entra na saída: $Y/D_y = 1/(1 + PK)$.'
        en: 'That is $Y/D_u$; $D_y$ enters at the output: $Y/D_y = 1/(1 + PK)$.'
  characteristic:
    prompt:
      pt: 'Qual é o polinômio característico de malha fechada?'
      en: 'What is the closed-loop characteristic polynomial?'
  rejects:
    prompt:
      pt: 'Um degrau em ${{label}}$ é rejeitado (não afeta $y_{ss}$)? Responda sim ou não.'
      en: 'Is a step in ${{label}}$ rejected (no effect on $y_{ss}$)? Answer yes or no.'
    solution_yes:
      pt: 'Sim: ganho estático de ${{label}}$ para $y$ igual a ${{gain}}$.'
      en: 'Yes: static gain from ${{label}}$ to $y$ equal to ${{gain}}$.'
    solution_no:
      pt: 'Não: ganho estático de ${{label}}$ para $y$ igual a ${{gain}}$.'
      en: 'No: static gain from ${{label}}$ to $y$ equal to ${{gain}}$.'
    mistakes:
      pd-rejects-du:
        pt: 'Não: em regime $K_D s \to 0$, o PD age como um P e só atenua $d_u$; rejeitar um distúrbio de carga em degrau exige um integrador no controlador.'
        en: 'No: in steady state $K_D s \to 0$, the PD acts as a P and only attenuates $d_u$; rejecting a step load disturbance needs an integrator in the controller.'
      dn-rejected:
        pt: 'Não: o ruído de medição entra como a referência ($R - D_n$); a malha não distingue $d_n$ de $r$ e $y_{ss}$ fica com $-d_n$.'
        en: 'No: measurement noise enters like the reference ($R - D_n$); the loop cannot tell $d_n$ from $r$, and $y_{ss}$ keeps $-d_n$.'
      attenuated:
        pt: 'Não: sem integrador no controlador, {{disturbance}} é apenas atenuado (ganho estático não nulo).'
        en: 'No: without an integrator in the controller, {{disturbance}} is only attenuated (non-zero static gain).'
      integrator-ignored:
        pt: 'Sim: o integrador do {{kind}} faz o ganho estático de {{disturbance}} para $y$ ser nulo, quaisquer que sejam os ganhos (com a malha estável).'
        en: 'Yes: the {{kind}}''s integrator makes the static gain from {{disturbance}} to $y$ zero, whatever the gains (with a stable loop).'
      plant-integrator-ignored:
        pt: 'Sim: o polo da planta em $s = 0$ faz o ganho estático $1/(1 + PK)$ de {{disturbance}} para $y$ ser nulo (com a malha estável).'
        en: 'Yes: the plant''s pole at $s = 0$ makes the static gain $1/(1 + PK)$ from {{disturbance}} to $y$ zero (with a stable loop).'
  rejected:
    prompt:
      pt: 'Quais distúrbios em degrau são rejeitados (não afetam $y_{ss}$)? Escolha uma opção: {{options}}.'
      en: 'Which step disturbances are rejected (do not affect $y_{ss}$)? Choose one option: {{options}}.'
    mistakes:
      pd-rejects-du_dy:
        pt: 'O PD não rejeita $d_u$ nem $d_y$: em regime $K_D s \to 0$ e ele age como um P. Só um integrador no controlador rejeita distúrbios em degrau.'
        en: 'The PD rejects neither $d_u$ nor $d_y$: in steady state $K_D s \to 0$ and it acts as a P. Only an integrator in the controller rejects step disturbances.'
      pd-rejects-du:
        pt: 'O PD não rejeita o distúrbio de carga $d_u$: só o integrador o faz.'
        en: 'The PD does not reject the load disturbance $d_u$: only an integrator does.'
      p-rejects:
        pt: 'O P só atenua $d_u$ e $d_y$ (tanto mais quanto maior $K_P$); não os rejeita.'
        en: 'The P only attenuates $d_u$ and $d_y$ (the more, the larger $K_P$); it does not reject them.'
      dn-rejected:
        pt: 'O ruído $d_n$ nunca é rejeitado: entra como a referência e $y_{ss} = r - d_n$.'
        en: 'The noise $d_n$ is never rejected: it enters like the reference and $y_{ss} = r - d_n$.'
      integrator-ignored:
        pt: 'O integrador do {{kind}} rejeita $d_u$ e $d_y$ em degrau, quaisquer que sejam os ganhos.'
        en: 'The {{kind}}''s integrator rejects step $d_u$ and $d_y$, whatever the gains.'
      plant-rejects-du:
        pt: 'Só $d_y$ é rejeitado, pelo polo da planta em $s = 0$; $d_u$ entra antes desse integrador e o {{kind}} só o atenua (ganho estático $1/K_P$).'
        en: 'Only $d_y$ is rejected, by the plant''s pole at $s = 0$; $d_u$ enters before that integrator and the {{kind}} only attenuates it (static gain $1/K_P$).'
      plant-integrator-ignored:
        pt: 'O polo da planta em $s = 0$ rejeita $d_y$: o ganho estático $1/(1 + PK)$ de $d_y$ para $y$ é nulo.'
        en: 'The plant''s pole at $s = 0$ rejects $d_y$: the static gain $1/(1 + PK)$ from $d_y$ to $y$ is zero.'
  large_gain:
    prompt:
      pt: 'Para que valor tende $y_{ss}$ quando $K_P \to \infty$?'
      en: 'What does $y_{ss}$ tend to as $K_P \to \infty$?'
    mistakes:
      dn-rejected:
        pt: 'O ruído não desaparece com $K_P$ grande: $y_{ss} \to r - d_n$.'
        en: 'The noise does not go away with a large $K_P$: $y_{ss} \to r - d_n$.'
      dn-sign:
        pt: 'Sinal de $d_n$: $E = R - Y - D_n$, logo $y_{ss} \to r - d_n$.'
        en: 'Sign of $d_n$: $E = R - Y - D_n$, so $y_{ss} \to r - d_n$.'
  large_gain_approx:
    prompt:
      pt: 'Para $K_P$ grande, aproxime $y_{ss}$ pelo termo dominante de cada contribuição.'
      en: 'For a large $K_P$, approximate $y_{ss}$ by the leading term of each contribution.'
    mistakes:
      approx-limit-only:
        pt: 'Pede-se a aproximação com os termos dominantes de cada distúrbio (como $d_u/K_P$), não só o limite.'
        en: 'The approximation with the leading term of each disturbance (such as $d_u/K_P$) is asked, not just the limit.'
explain:
  output:
    title:
      pt: 'Saída com distúrbios'
      en: 'Output with disturbances'
  stability:
    title:
      pt: 'Estabilidade'
      en: 'Stability'
    stable:
      pt: 'Polinômio característico ${{ch}}$: todas as raízes no semiplano esquerdo, a malha é estável e o teorema do valor final se aplica.'
      en: 'Characteristic polynomial ${{ch}}$: every root in the left half plane, the loop is stable and the final value theorem applies.'
    assumed:
      pt: 'Polinômio característico ${{ch}}$. Supõe-se a malha estável (Routh: ${{conditions}}$).'
      en: 'Characteristic polynomial ${{ch}}$. The loop is assumed stable (Routh: ${{conditions}}$).'
  steady_state:
    title:
      pt: 'Regime permanente'
      en: 'Steady state'
    body:
      pt: |-
        Para degraus ($R = r/s$, $D_u = d_u/s$, ...), pelo teorema do valor final:

        $$y_{ss} = \lim_{s\to 0} sY(s) = {{gr}}\,(r - d_n) + {{gdu}}\,d_u + {{gdy}}\,d_y$$
      en: |-
        For steps ($R = r/s$, $D_u = d_u/s$, ...), by the final value theorem:

        $$y_{ss} = \lim_{s\to 0} sY(s) = {{gr}}\,(r - d_n) + {{gdu}}\,d_u + {{gdy}}\,d_y$$
    body_value:
      pt: |-
        Para degraus ($R = r/s$, $D_u = d_u/s$, ...), pelo teorema do valor final:

        $$y_{ss} = \lim_{s\to 0} sY(s) = {{gr}}\,(r - d_n) + {{gdu}}\,d_u + {{gdy}}\,d_y$$

        $$y_{ss} = {{y}}$$
      en: |-
        For steps ($R = r/s$, $D_u = d_u/s$, ...), by the final value theorem:

        $$y_{ss} = \lim_{s\to 0} sY(s) = {{gr}}\,(r - d_n) + {{gdu}}\,d_u + {{gdy}}\,d_y$$

        $$y_{ss} = {{y}}$$
  rejected:
    title:
      pt: 'Distúrbios rejeitados'
      en: 'Rejected disturbances'
    body:
      pt: '{{rejected}} {{action}} O ruído $d_n$ nunca é rejeitado: entra como a referência.'
      en: '{{rejected}} {{action}} The noise $d_n$ is never rejected: it enters like the reference.'
    some:
      pt: 'Rejeitados: {{names}}.'
      en: 'Rejected: {{names}}.'
    none:
      pt: 'Nenhum distúrbio é rejeitado.'
      en: 'No disturbance is rejected.'
    integral:
      pt: 'O integrador do controlador anula o ganho estático de $d_u$ e $d_y$.'
      en: 'The controller''s integrator zeroes the static gain of $d_u$ and $d_y$.'
    attenuated:
      pt: 'Sem integrador, $d_u$ e $d_y$ são só atenuados (tanto mais quanto maior $K_P$).'
      en: 'Without an integrator, $d_u$ and $d_y$ are only attenuated (the more, the larger $K_P$).'
    plant_integrator:
      pt: 'O polo da planta em $s = 0$ anula o ganho estático $1/(1 + PK)$ de $d_y$; $d_u$ entra antes desse integrador e, sem integrador no controlador, é só atenuado (ganho estático $1/K_P$).'
      en: 'The plant''s pole at $s = 0$ zeroes the static gain $1/(1 + PK)$ of $d_y$; $d_u$ enters before that integrator and, without an integrator in the controller, is only attenuated (static gain $1/K_P$).'
    attenuated_pd:
      pt: 'Sem integrador, $d_u$ e $d_y$ são só atenuados (tanto mais quanto maior $K_P$); o termo derivativo não atua em regime ($K_D s \to 0$).'
      en: 'Without an integrator, $d_u$ and $d_y$ are only attenuated (the more, the larger $K_P$); the derivative term does nothing in steady state ($K_D s \to 0$).'
  large_gain:
    title:
      pt: 'Ganho $K_P$ grande'
      en: 'Large gain $K_P$'
    body:
      pt: |-
        Com $K_P \to \infty$ (os demais parâmetros fixos):

        $$y_{ss} \approx {{approx}} \;\longrightarrow\; {{limit}}$$
      en: |-
        As $K_P \to \infty$ (the other parameters fixed):

        $$y_{ss} \approx {{approx}} \;\longrightarrow\; {{limit}}$$
figures:
  disturbances:
    pt: 'Resposta de $y(t)$: $r$ em $t = 0$; $d_u$, $d_y$, $d_n$ aplicados depois, um de cada vez.'
    en: 'Response $y(t)$: $r$ at $t = 0$; $d_u$, $d_y$, $d_n$ applied later, one at a time.'
  disturbances_symbolic:
    pt: 'Resposta de $y(t)$: $r$ em $t = 0$; $d_u$, $d_y$, $d_n$ aplicados depois, um de cada vez (amplitudes simbólicas tomadas iguais a 1).'
    en: 'Response $y(t)$: $r$ at $t = 0$; $d_u$, $d_y$, $d_n$ applied later, one at a time (symbolic amplitudes taken as 1).'
