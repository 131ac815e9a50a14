# Texts of the kind ess (exgen/kinds/ess.py): see exgen/kinds/kit/text.py
description:
  pt: 'Erro estacionário: tipo do sistema, constantes Kp, Kv, Ka, erro ao degrau, à rampa e à parábola; com dinâmica do sensor H(s): o erro de z versus o comportamento de y, e o pré-filtro F = H'
  en: 'Steady-state error: system type, constants Kp, Kv, Ka, error to a step, a ramp and a parabola; with sensor dynamics H(s): the error of z versus the behaviour of y, and the prefilter F = H'
questions:
  type:
    pt: 'o tipo do sistema (de H·G)'
    en: 'the system type (of H·G)'
  Kp:
    pt: 'a constante de erro de posição Kp'
    en: 'the position error constant Kp'
  Kv:
    pt: 'a constante de erro de velocidade Kv'
    en: 'the velocity error constant Kv'
  Ka:
    pt: 'a constante de erro de aceleração Ka'
    en: 'the acceleration error constant Ka'
  e_ss:
    pt: 'o erro estacionário de e = r − z para a entrada'
    en: 'the steady-state error of e = r − z for the input'
  e_ss_step:
    pt: 'o erro estacionário ao degrau unitário'
    en: 'the steady-state error to a unit step'
  e_ss_ramp:
    pt: 'o erro estacionário à rampa unitária'
    en: 'the steady-state error to a unit ramp'
  e_ss_parabola:
    pt: 'o erro estacionário à parábola unitária'
    en: 'the steady-state error to a unit parabola'
  stable:
    pt: 'se a malha fechada é estável (sim/não)'
    en: 'whether the closed loop is stable (yes/no)'
  steady_state:
    pt: 'se e(t) tende a um valor finito (sim/não)'
    en: 'whether e(t) tends to a finite value (yes/no)'
  E_R:
    pt: 'a função de transferência E(s)/R(s)'
    en: 'the transfer function E(s)/R(s)'
  Y_R:
    pt: 'a função de transferência Y(s)/R(s)'
    en: 'the transfer function Y(s)/R(s)'
  y_ss:
    pt: 'o valor final de y (com F = 1 ou o F dado)'
    en: 'the final value of y (with F = 1 or the given F)'
  e_y_ss:
    pt: 'o erro estacionário de ê = r̂ − y (com F = 1 ou o F dado)'
    en: 'the steady-state error of ê = r̂ − y (with F = 1 or the given F)'
  y_ss_H:
    pt: 'o valor final de y com o pré-filtro F = H'
    en: 'the final value of y with the prefilter F = H'
  e_y_ss_H:
    pt: 'o erro estacionário de ê = r̂ − y com F = H'
    en: 'the steady-state error of ê = r̂ − y with F = H'
  prefilter:
    pt: 'o pré-filtro F(s) que faz y seguir r̂ como z segue r'
    en: 'the prefilter F(s) that makes y follow r̂ as z follows r'
context:
  G:
    pt: 'G(s) em LaTeX'
    en: 'G(s) in LaTeX'
  H:
    pt: 'H(s) em LaTeX (1 sem sensor)'
    en: 'H(s) in LaTeX (1 without a sensor)'
  F:
    pt: 'F(s) em LaTeX (1 sem pré-filtro)'
    en: 'F(s) in LaTeX (1 without a prefilter)'
  HG:
    pt: 'H(s)G(s) em LaTeX'
    en: 'H(s)G(s) in LaTeX'
  delta:
    pt: 'o polinômio característico da malha fechada em LaTeX'
    en: 'the closed-loop characteristic polynomial in LaTeX'
  input:
    pt: 'a (primeira) entrada, por extenso'
    en: 'the (first) input, in words'
  input_r:
    pt: 'a (primeira) entrada em LaTeX, r(t) = ...'
    en: 'the (first) input in LaTeX, r(t) = ...'
  inputs:
    pt: 'todas as entradas, por extenso'
    en: 'all the inputs, in words'
  has_sensor:
    pt: 'verdadeiro quando há H(s)'
    en: 'true when there is an H(s)'
  has_prefilter:
    pt: 'verdadeiro quando há F(s)'
    en: 'true when there is an F(s)'
words:
  root:
    pt: '{{n}} raiz'
    en: '{{n}} root'
  roots:
    pt: '{{n}} raízes'
    en: '{{n}} roots'
  no_pole:
    pt: 'nenhum polo'
    en: 'no pole'
  pole:
    pt: '1 polo'
    en: '1 pole'
  poles:
    pt: '{{n}} polos'
    en: '{{n}} poles'
  and:
    pt: ' e '
    en: ' and '
inputs:
  step:
    pt: 'degrau unitário'
    en: 'unit step'
  ramp:
    pt: 'rampa unitária'
    en: 'unit ramp'
  parabola:
    pt: 'parábola unitária'
    en: 'unit parabola'
to_inputs:
  step:
    pt: 'ao degrau unitário'
    en: 'a unit step'
  ramp:
    pt: 'à rampa unitária'
    en: 'a unit ramp'
  parabola:
    pt: 'à parábola unitária'
    en: 'a unit parabola'
constants:
  Kp:
    pt: 'posição'
    en: 'position'
  Kv:
    pt: 'velocidade'
    en: 'velocity'
  Ka:
    pt: 'aceleração'
    en: 'acceleration'
ask:
  type:
    prompt:
      pt: 'Qual é o tipo do sistema (número de polos de ${{LT}}$ em $s = 0$)?'
      en: 'What is the system type (number of poles of ${{LT}}$ at $s = 0$)?'
    solution:
      pt: 'Tipo {{type}}.'
      en: 'Type {{type}}.'
    mistakes:
      type-of-G:
        pt: 'O tipo que importa é o da malha aberta H(s)G(s) (número de polos de H·G em s = 0), não o de G(s) sozinha.'
        en: 'The type that matters is that of the open loop H(s)G(s) (number of poles of H·G at s = 0), not that of G(s) alone.'
  constant:
    prompt:
      pt: 'Quanto vale a constante de erro de {{word}} ${{K}}$? (Escreva oo ou ∞ para infinito.)'
      en: 'What is the {{word}} error constant ${{K}}$? (Write oo or ∞ for infinity.)'
    mistakes:
      constant-of-G:
        pt: '{{name}} se calcula com a malha aberta H(s)G(s), não com G(s) sozinha.'
        en: '{{name}} is computed from the open loop H(s)G(s), not from G(s) alone.'
  e_ss:
    prompt:
      pt: 'Qual é o erro estacionário $e_{ss}$ de $e(t) = r(t) - {{z}}(t)$ para ${{r}}$ ({{input}})? (Escreva oo ou ∞ se o erro crescer sem limite.)'
      en: 'What is the steady-state error $e_{ss}$ of $e(t) = r(t) - {{z}}(t)$ for ${{r}}$ (a {{input}})? (Write oo or ∞ if the error grows without bound.)'
    mistakes:
      1/Kp:
        pt: 'Ao degrau, e_ss = 1/(1 + Kp), não 1/Kp.'
        en: 'For a step, e_ss = 1/(1 + Kp), not 1/Kp.'
      1/Kv-for-step:
        pt: '1/Kv é o erro à rampa; ao degrau, e_ss = 1/(1 + Kp).'
        en: '1/Kv is the error to a ramp; for a step, e_ss = 1/(1 + Kp).'
      1/(1+Kp)-for-ramp:
        pt: '1/(1 + Kp) é o erro ao degrau; à rampa, e_ss = 1/Kv.'
        en: '1/(1 + Kp) is the error to a step; for a ramp, e_ss = 1/Kv.'
      1/(1+Kv):
        pt: 'À rampa, e_ss = 1/Kv (não 1/(1 + Kv)).'
        en: 'For a ramp, e_ss = 1/Kv (not 1/(1 + Kv)).'
      1/Kv-for-parabola:
        pt: '1/Kv é o erro à rampa; à parábola, e_ss = 1/Ka.'
        en: '1/Kv is the error to a ramp; for a parabola, e_ss = 1/Ka.'
      1/(1+Ka):
        pt: 'À parábola, e_ss = 1/Ka (não 1/(1 + Ka)).'
        en: 'For a parabola, e_ss = 1/Ka (not 1/(1 + Ka)).'
      ignoring-sensor:
        pt: 'Esse é o erro com realimentação unitária; com o sensor, E/R = 1/(1 + H(s)G(s)).'
        en: 'That is the error with unity feedback; with the sensor, E/R = 1/(1 + H(s)G(s)).'
  stable:
    prompt:
      pt: 'A malha fechada é estável?'
      en: 'Is the closed loop stable?'
    'yes':
      pt: 'Sim.'
      en: 'Yes.'
    'no':
      pt: 'Não.'
      en: 'No.'
    mistakes:
      marginal-as-stable:
        pt: 'Há polos simples sobre o eixo imaginário: a malha é marginalmente estável (oscila), não estável.'
        en: 'There are simple poles on the imaginary axis: the loop is marginally stable (it oscillates), not stable.'
      positive-coefficients:
        pt: 'Todos os coeficientes positivos não bastam: a primeira coluna de Routh troca de sinal.'
        en: 'All coefficients positive is not enough: the Routh first column changes sign.'
  steady_state:
    prompt:
      pt: 'Para a entrada ${{r}}$, o erro $e(t) = r(t) - {{z}}(t)$ tende a um valor finito?'
      en: 'For the input ${{r}}$, does the error $e(t) = r(t) - {{z}}(t)$ tend to a finite value?'
    mistakes:
      unstable-no-steady-state:
        pt: 'A malha fechada não é estável: e(t) não converge e o teorema do valor final não se aplica (o limite de sE(s) não tem significado).'
        en: 'The closed loop is not stable: e(t) does not converge and the final value theorem does not apply (the limit of sE(s) means nothing).'
      unbounded-error:
        pt: 'Com tipo {{type}}, o erro à {{input}} cresce sem limite: s·E(s) ainda tem polo em s = 0.'
        en: 'With type {{type}} the error to a {{input}} grows without bound: s·E(s) still has a pole at s = 0.'
  E_R:
    prompt:
      pt: 'Escreva $E(s)/R(s)$, com $E = R - {{Z}}$.'
      en: 'Write $E(s)/R(s)$, with $E = R - {{Z}}$.'
    mistakes:
      ignoring-sensor:
        pt: 'Com sensor, E/R = 1/(1 + H(s)G(s)); H não pode ser omitido.'
        en: 'With a sensor, E/R = 1/(1 + H(s)G(s)); H cannot be left out.'
      z-over-r:
        pt: 'Essa é {{Z}}/R = H·G/(1 + H·G); E/R = 1 − {{Z}}/R = 1/(1 + H·G).'
        en: 'That is {{Z}}/R = H·G/(1 + H·G); E/R = 1 − {{Z}}/R = 1/(1 + H·G).'
  Y_R:
    prompt:
      pt: 'Escreva $Y(s)/R(s)$.'
      en: 'Write $Y(s)/R(s)$.'
    mistakes:
      z-for-y:
        pt: 'Essa é Z/R = H·G/(1 + H·G); a saída é Y = G/(1 + H·G)·R (Z = H·Y é a medida do sensor).'
        en: 'That is Z/R = H·G/(1 + H·G); the output is Y = G/(1 + H·G)·R (Z = H·Y is the sensor''s reading).'
      ignoring-sensor:
        pt: 'Com sensor, Y/R = G/(1 + H(s)G(s)); H não pode ser omitido.'
        en: 'With a sensor, Y/R = G/(1 + H(s)G(s)); H cannot be left out.'
  prefilter_words:
    given:
      pt: 'o pré-filtro $F(s)$'
      en: 'the prefilter $F(s)$'
    none:
      pt: '$F = 1$, isto é, $R = \hat R$'
      en: '$F = 1$, that is $R = \hat R$'
  y_ss:
    prompt:
      pt: 'Para $\hat r(t)$ {{input}} (com {{prefilter}}), para que valor tende $y(t)$? (Escreva oo ou ∞ se crescer sem limite.)'
      en: 'For $\hat r(t)$ a {{input}} (with {{prefilter}}), what does $y(t)$ tend to? (Write oo or ∞ if it grows without bound.)'
    mistakes:
      z-for-y:
        pt: 'Esse é o valor final de z (a medida do sensor), não o de y: com sensor, Y = G/(1 + HG)·R.'
        en: 'That is the final value of z (the sensor''s reading), not of y: with a sensor, Y = G/(1 + HG)·R.'
      y-tracks-r:
        pt: 'y não segue r: o tipo de H·G diz como z (não y) se comporta em relação a r.'
        en: 'y does not follow r: the type of H·G tells how z (not y) behaves with respect to r.'
  e_y_ss:
    prompt:
      pt: 'Com {{prefilter}}, quanto vale o erro estacionário $\hat e_{ss}$ de $\hat e(t) = \hat r(t) - y(t)$ para $\hat r(t)$ {{input}}? (Escreva oo ou ∞ se crescer sem limite.)'
      en: 'With {{prefilter}}, what is the steady-state error $\hat e_{ss}$ of $\hat e(t) = \hat r(t) - y(t)$ for $\hat r(t)$ a {{input}}? (Write oo or ∞ if it grows without bound.)'
    mistakes:
      z-error-for-y:
        pt: 'Esse é o erro de z (e = r − z). Com dinâmica do sensor, nada se afirma sobre y a partir dele: calcule Ê = R̂ − Y = (1 + G(H − F))/(1 + HG)·R̂.'
        en: 'That is the error of z (e = r − z). With sensor dynamics it says nothing about y: compute Ê = R̂ − Y = (1 + G(H − F))/(1 + HG)·R̂.'
  y_ss_H:
    prompt:
      pt: 'Com o pré-filtro $F(s) = H(s)$ e $\hat r(t)$ {{input}}, para que valor tende $y(t)$? (Escreva oo ou ∞ se crescer sem limite.)'
      en: 'With the prefilter $F(s) = H(s)$ and $\hat r(t)$ a {{input}}, what does $y(t)$ tend to? (Write oo or ∞ if it grows without bound.)'
    mistakes:
      forgot-prefilter:
        pt: 'Esse é o valor sem pré-filtro (F = 1); com F = H, Y/R̂ = H·G/(1 + H·G).'
        en: 'That is the value without a prefilter (F = 1); with F = H, Y/R̂ = H·G/(1 + H·G).'
  e_y_ss_H:
    prompt:
      pt: 'Com o pré-filtro $F(s) = H(s)$, quanto vale $\hat e_{ss}$ para $\hat r(t)$ {{input}}? (Escreva oo ou ∞ se crescer sem limite.)'
      en: 'With the prefilter $F(s) = H(s)$, what is $\hat e_{ss}$ for $\hat r(t)$ a {{input}}? (Write oo or ∞ if it grows without bound.)'
    mistakes:
      forgot-prefilter:
        pt: 'Esse é o erro sem pré-filtro (F = 1); com F = H, Ê/R̂ = E/R = 1/(1 + H·G).'
        en: 'That is the error without a prefilter (F = 1); with F = H, Ê/R̂ = E/R = 1/(1 + H·G).'
  prefilter:
    prompt:
      pt: 'Que pré-filtro $F(s)$, com $R = F\hat R$, faz $Y/\hat R = Z/R$ (e portanto $\hat E/\hat R = E/R$)?'
      en: 'Which prefilter $F(s)$, with $R = F\hat R$, makes $Y/\hat R = Z/R$ (and so $\hat E/\hat R = E/R$)?'
    mistakes:
      inverse-sensor:
        pt: 'F = 1/H não dá Y/R̂ = Z/R; a escolha das notas é F(s) = H(s), que deixa Ê/R̂ = E/R = 1/(1 + HG).'
        en: 'F = 1/H does not give Y/R̂ = Z/R; the notes'' choice is F(s) = H(s), which leaves Ê/R̂ = E/R = 1/(1 + HG).'
      no-prefilter:
        pt: 'Sem pré-filtro (F = 1), o tipo de H·G não diz nada sobre y; com F(s) = H(s), Y/R̂ = Z/R.'
        en: 'Without a prefilter (F = 1) the type of H·G says nothing about y; with F(s) = H(s), Y/R̂ = Z/R.'
explain:
  loop:
    title:
      pt: 'Funções de transferência da malha'
      en: 'Loop transfer functions'
    sensor:
      pt: 'Com $Z = HY$ e $E = R - Z$:{{body}}'
      en: 'With $Z = HY$ and $E = R - Z$:{{body}}'
    unity:
      pt: 'Realimentação unitária ($H = 1$, $z = y$):{{body}}'
      en: 'Unity feedback ($H = 1$, $z = y$):{{body}}'
  stability:
    title:
      pt: 'Estabilidade da malha fechada'
      en: 'Closed-loop stability'
    body:
      pt: 'Polinômio característico (sem cancelamentos entre blocos): $$\Delta(s) = {{delta}}$$ Tabela de Routh: {{conclusion}}'
      en: 'Characteristic polynomial (no cancellation between blocks): $$\Delta(s) = {{delta}}$$ Routh table: {{conclusion}}'
    stable:
      pt: 'nenhuma troca de sinal na primeira coluna: a malha fechada é estável e o teorema do valor final se aplica.'
      en: 'no sign change in the first column: the closed loop is stable and the final value theorem applies.'
    marginal:
      pt: '{{jw}} sobre o eixo imaginário: a malha fechada é marginalmente estável; $e(t)$ oscila e não há valor final.'
      en: '{{jw}} on the imaginary axis: the closed loop is marginally stable; $e(t)$ oscillates and has no final value.'
    unstable:
      pt: '{{rhp}} no semiplano direito: a malha fechada é instável; os sinais crescem sem limite e o teorema do valor final não se aplica (não há regime permanente).'
      en: '{{rhp}} in the right half plane: the closed loop is unstable; the signals grow without bound and the final value theorem does not apply (there is no steady state).'
  type:
    title:
      pt: 'Tipo do sistema'
      en: 'System type'
    body:
      pt: '${{LT}} = {{L}}$ tem {{poles}} em $s = 0$: o sistema é do **tipo {{type}}**.'
      en: '${{LT}} = {{L}}$ has {{poles}} at $s = 0$: the system is of **type {{type}}**.'
  constants:
    title:
      pt: 'Constantes de erro'
      en: 'Error constants'
  ess:
    title:
      pt: 'Erro estacionário (teorema do valor final)'
      en: 'Steady-state error (final value theorem)'
    line:
      pt: '- {{input}} (${{r}}$): $${{limit}}$$'
      en: '- {{input}} (${{r}}$): $${{limit}}$$'
    line_reason:
      pt: '- {{input}} (${{r}}$): $${{limit}}$$ ({{reason}})'
      en: '- {{input}} (${{r}}$): $${{limit}}$$ ({{reason}})'
  no_ess:
    title:
      pt: 'Erro estacionário'
      en: 'Steady-state error'
    body:
      pt: 'Não há erro estacionário: {{reason}}.'
      en: 'There is no steady-state error: {{reason}}.'
  output:
    title:
      pt: 'A saída y com dinâmica do sensor'
      en: 'The output y with sensor dynamics'
    body:
      pt: 'O tipo de $HG$ prevê $z$, não $y$. Para $\hat r$ {{input}}, {{prefilter}}: $$y_{ss} = \lim_{s \to 0} s\,\frac{G F}{1 + HG}\hat R(s) = {{y}}, \qquad \hat e_{ss} = \lim_{s \to 0} s\,\frac{1 + G(H - F)}{1 + HG}\hat R(s) = {{e}}$$'
      en: 'The type of $HG$ predicts $z$, not $y$. For $\hat r$ a {{input}}, {{prefilter}}: $$y_{ss} = \lim_{s \to 0} s\,\frac{G F}{1 + HG}\hat R(s) = {{y}}, \qquad \hat e_{ss} = \lim_{s \to 0} s\,\frac{1 + G(H - F)}{1 + HG}\hat R(s) = {{e}}$$'
    given:
      pt: 'com o pré-filtro $F(s)$'
      en: 'with the prefilter $F(s)$'
    none:
      pt: 'com $F = 1$ ($R = \hat R$)'
      en: 'with $F = 1$ ($R = \hat R$)'
  prefilter:
    title:
      pt: 'Pré-filtro F = H'
      en: 'Prefilter F = H'
    body:
      pt: 'Com $F(s) = H(s) = {{H}}$: $\frac{Y}{\hat R} = \frac{HG}{1 + HG} = \frac{Z}{R}$ e $\frac{\hat E}{\hat R} = \frac{1}{1 + HG} = \frac{E}{R}$, logo $$\hat e_{ss} = e_{ss} = {{e}}, \qquad y_{ss} = {{y}}.$$ O comportamento de $y$ em relação a $\hat r$ é o de $z$ em relação a $r$.'
      en: 'With $F(s) = H(s) = {{H}}$: $\frac{Y}{\hat R} = \frac{HG}{1 + HG} = \frac{Z}{R}$ and $\frac{\hat E}{\hat R} = \frac{1}{1 + HG} = \frac{E}{R}$, so $$\hat e_{ss} = e_{ss} = {{e}}, \qquad y_{ss} = {{y}}.$$ The behaviour of $y$ with respect to $\hat r$ is that of $z$ with respect to $r$.'
figures:
  response:
    pt: 'Resposta de {{signal}} {{input}} (simulação numérica){{mark}}.'
    en: 'Response of {{signal}} to {{input}} (numerical simulation){{mark}}.'
  with_F_H:
    pt: '$y(t)$ (com $F = H$)'
    en: '$y(t)$ (with $F = H$)'
  marked:
    pt: '; o erro estacionário está marcado'
    en: '; the steady-state error is marked'
