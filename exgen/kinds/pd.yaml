# Texts of the kind pd (exgen/kinds/pd.py): see exgen/kinds/kit/text.py
description:
  pt: 'Projeto de controlador PD para planta de 2ª ordem b/(s² + a₁s + a₀): ganhos a partir de ζ e ωn ou das especificações, ζ e ωn a partir dos ganhos, zero de malha fechada, α'
  en: 'PD design for a second-order plant b/(s² + a₁s + a₀): gains from ζ and ωn or from the specs, ζ and ωn from the gains, closed-loop zero, α'
questions:
  gains:
    pt: 'ganhos K_P e K_D (atribuições)'
    en: 'gains K_P and K_D (assignments)'
  zeta:
    pt: 'coeficiente de amortecimento ζ de malha fechada'
    en: 'closed-loop damping ratio ζ'
  wn:
    pt: 'frequência natural ωn de malha fechada'
    en: 'closed-loop natural frequency ωn'
  zero:
    pt: 'zero de malha fechada −K_P/K_D'
    en: 'closed-loop zero −K_P/K_D'
  alpha:
    pt: 'α em T = βTm + sαTm'
    en: 'α in T = βTm + sαTm'
  poles:
    pt: 'polos de malha fechada (lista)'
    en: 'closed-loop poles (list)'
  characteristic:
    pt: 'polinômio característico de malha fechada'
    en: 'closed-loop characteristic polynomial'
  closed_loop:
    pt: 'função de transferência de malha fechada T(s)'
    en: 'closed-loop transfer function T(s)'
  overshoot:
    pt: 'sobressinal máximo (%) de Tm'
    en: 'maximum overshoot (%) of Tm'
  peak_time:
    pt: 'tempo de pico de Tm'
    en: 'peak time of Tm'
  settling_time:
    pt: 'tempo de acomodação (2 %) de Tm'
    en: 'settling time (2 %) of Tm'
context:
  plant:
    pt: 'LaTeX da planta P(s)'
    en: 'LaTeX of the plant P(s)'
  controller:
    pt: 'LaTeX de K(s) = K_P + K_D s'
    en: 'LaTeX of K(s) = K_P + K_D s'
  zeta:
    pt: 'LaTeX de ζ'
    en: 'LaTeX of ζ'
  wn:
    pt: 'LaTeX de ωn'
    en: 'LaTeX of ωn'
  KP:
    pt: 'LaTeX de K_P'
    en: 'LaTeX of K_P'
  KD:
    pt: 'LaTeX de K_D'
    en: 'LaTeX of K_D'
  overshoot:
    pt: 'LaTeX do sobressinal em %'
    en: 'LaTeX of the overshoot in %'
  peak_time:
    pt: 'LaTeX do tempo de pico'
    en: 'LaTeX of the peak time'
  settling_time:
    pt: 'LaTeX do tempo de acomodação'
    en: 'LaTeX of the settling time'
  b:
    pt: 'ganho b da planta'
    en: 'plant gain b'
  a1:
    pt: 'coeficiente a₁ da planta'
    en: 'plant coefficient a₁'
  a0:
    pt: 'coeficiente a₀ da planta'
    en: 'plant coefficient a₀'
ask:
  gains:
    prompt:
      pt: 'Determine os ganhos $K_P$ e $K_D$ do controlador PD (responda na forma $K_P = \ldots;\ K_D = \ldots$).'
      en: 'Find the gains $K_P$ and $K_D$ of the PD controller (answer as $K_P = \ldots,\ K_D = \ldots$).'
    prompt_symbolic:
      pt: 'Em função de $\zeta$ e $\omega_n$, determine $K_P$ e $K_D$ (responda na forma $K_P = \ldots;\ K_D = \ldots$, usando `zeta` e `omega_n`).'
      en: 'In terms of $\zeta$ and $\omega_n$, find $K_P$ and $K_D$ (answer as $K_P = \ldots,\ K_D = \ldots$, using `zeta` and `omega_n`).'
    solution:
      pt: '$K_P = {{kp}}$, $K_D = {{kd}}$ (projeto único).'
      en: '$K_P = {{kp}}$, $K_D = {{kd}}$ (the design is unique).'
    mistakes:
      kd-without-a1:
        pt: '$K_P$ está certo, mas $K_D$ não: o coeficiente de $s$ em malha fechada é $a_1 + bK_D$; o amortecimento próprio da planta ($a_1$) deve ser descontado: $K_D = (2\zeta\omega_n - a_1)/b$.'
        en: '$K_P$ is right, $K_D$ is not: the coefficient of $s$ in closed loop is $a_1 + bK_D$; the plant''s own damping ($a_1$) must be subtracted: $K_D = (2\zeta\omega_n - a_1)/b$.'
      kp-not-squared:
        pt: '$K_D$ está certo, mas $K_P$ não: o termo independente é $\omega_n^2$, não $\omega_n$.'
        en: '$K_D$ is right, $K_P$ is not: the constant term is $\omega_n^2$, not $\omega_n$.'
      kp-without-a0:
        pt: '$K_D$ está certo, mas $K_P$ não: o termo independente em malha fechada é $a_0 + bK_P$, logo $K_P = (\omega_n^2 - a_0)/b$.'
        en: '$K_D$ is right, $K_P$ is not: the closed-loop constant term is $a_0 + bK_P$, so $K_P = (\omega_n^2 - a_0)/b$.'
      notes-formula:
        pt: 'As fórmulas $K_P = \omega_n^2$ e $K_D = 2\zeta\omega_n - 1$ valem só para a planta $1/(s^2 + s)$ das notas; iguale os coeficientes para esta planta.'
        en: '$K_P = \omega_n^2$ and $K_D = 2\zeta\omega_n - 1$ hold only for the notes'' plant $1/(s^2 + s)$; match the coefficients for this plant.'
      without-b:
        pt: 'Faltou dividir pelo ganho $b$ da planta: em malha fechada aparecem $bK_P$ e $bK_D$.'
        en: 'You forgot to divide by the plant gain $b$: the closed loop has $bK_P$ and $bK_D$.'
      swapped:
        pt: 'Os valores estão trocados: $K_P$ ajusta o termo independente ($\omega_n^2$) e $K_D$ o coeficiente de $s$ ($2\zeta\omega_n$).'
        en: 'The values are swapped: $K_P$ sets the constant term ($\omega_n^2$) and $K_D$ the coefficient of $s$ ($2\zeta\omega_n$).'
  zeta:
    prompt:
      pt: 'Quanto vale o coeficiente de amortecimento $\zeta$ de malha fechada?'
      en: 'What is the closed-loop damping ratio $\zeta$?'
    solution:
      pt: '$\zeta = {{value}}$'
      en: '$\zeta = {{value}}$'
    mistakes:
      zeta-notes-formula:
        pt: 'A fórmula $\zeta = (1 + K_D)/(2\sqrt{K_P})$ é a da planta $1/(s^2+s)$ das notas; aqui $\zeta = (a_1 + bK_D)/(2\omega_n)$ com $\omega_n = \sqrt{a_0 + bK_P}$.'
        en: '$\zeta = (1 + K_D)/(2\sqrt{K_P})$ is the formula for the notes'' plant $1/(s^2+s)$; here $\zeta = (a_1 + bK_D)/(2\omega_n)$ with $\omega_n = \sqrt{a_0 + bK_P}$.'
      zeta-without-sqrt:
        pt: 'Divida por $2\omega_n$, não por $2\omega_n^2$: o coeficiente de $s$ é $2\zeta\omega_n$.'
        en: 'Divide by $2\omega_n$, not by $2\omega_n^2$: the coefficient of $s$ is $2\zeta\omega_n$.'
      zeta-without-2:
        pt: 'Faltou o fator 2: o coeficiente de $s$ é $2\zeta\omega_n$.'
        en: 'The factor 2 is missing: the coefficient of $s$ is $2\zeta\omega_n$.'
      zeta-without-a1:
        pt: 'O amortecimento próprio da planta também conta: o coeficiente de $s$ é $a_1 + bK_D$.'
        en: 'The plant''s own damping counts too: the coefficient of $s$ is $a_1 + bK_D$.'
      zeta-log10:
        pt: 'Use o logaritmo natural ($\ln$), não o decimal: $\zeta = -\ln M_p/\sqrt{\pi^2 + \ln^2 M_p}$.'
        en: 'Use the natural logarithm ($\ln$), not log base 10: $\zeta = -\ln M_p/\sqrt{\pi^2 + \ln^2 M_p}$.'
      zeta-no-sqrt:
        pt: 'Faltou resolver para $\zeta$: de $M_p = e^{-\zeta\pi/\sqrt{1-\zeta^2}}$ vem $\zeta = -\ln M_p/\sqrt{\pi^2 + \ln^2 M_p}$, não $-\ln M_p/\pi$.'
        en: 'Solve for $\zeta$: $M_p = e^{-\zeta\pi/\sqrt{1-\zeta^2}}$ gives $\zeta = -\ln M_p/\sqrt{\pi^2 + \ln^2 M_p}$, not $-\ln M_p/\pi$.'
  wn:
    prompt:
      pt: 'Quanto vale a frequência natural $\omega_n$ de malha fechada (rad/s)?'
      en: 'What is the closed-loop natural frequency $\omega_n$ (rad/s)?'
    solution:
      pt: '$\omega_n = {{value}}$ rad/s'
      en: '$\omega_n = {{value}}$ rad/s'
    mistakes:
      wn-not-sqrt:
        pt: 'O termo independente é $\omega_n^2$: tire a raiz quadrada.'
        en: 'The constant term is $\omega_n^2$: take the square root.'
      wn-notes-formula:
        pt: '$\omega_n = \sqrt{K_P}$ vale só para a planta $1/(s^2+s)$; aqui $\omega_n = \sqrt{a_0 + bK_P}$.'
        en: '$\omega_n = \sqrt{K_P}$ holds only for the plant $1/(s^2+s)$; here $\omega_n = \sqrt{a_0 + bK_P}$.'
      wn-is-wd:
        pt: '$\pi/t_p$ é a frequência amortecida $\omega_d = \omega_n\sqrt{1-\zeta^2}$, não $\omega_n$.'
        en: '$\pi/t_p$ is the damped frequency $\omega_d = \omega_n\sqrt{1-\zeta^2}$, not $\omega_n$.'
      ts-4-over-wn:
        pt: 'O tempo de acomodação (2 %) é $t_s = 4/(\zeta\omega_n)$, não $4/\omega_n$.'
        en: 'The (2 %) settling time is $t_s = 4/(\zeta\omega_n)$, not $4/\omega_n$.'
      ts-5-percent:
        pt: '$t_s = 3/(\zeta\omega_n)$ é o critério de 5 %; o enunciado usa 2 %: $t_s = 4/(\zeta\omega_n)$.'
        en: '$t_s = 3/(\zeta\omega_n)$ is the 5 % criterion; the statement uses 2 %: $t_s = 4/(\zeta\omega_n)$.'
  zero:
    prompt:
      pt: 'Onde fica o zero de malha fechada?'
      en: 'Where is the closed-loop zero?'
    solution:
      pt: '$s = -K_P/K_D = {{value}}$'
      en: '$s = -K_P/K_D = {{value}}$'
    mistakes:
      zero-inverted:
        pt: 'O zero é a raiz de $K_P + K_D s = 0$: $s = -K_P/K_D$, não $-K_D/K_P$.'
        en: 'The zero is the root of $K_P + K_D s = 0$: $s = -K_P/K_D$, not $-K_D/K_P$.'
      zero-sign:
        pt: 'Sinal errado: $K_P + K_D s = 0$ dá $s = -K_P/K_D$ (semiplano esquerdo para ganhos positivos).'
        en: 'Wrong sign: $K_P + K_D s = 0$ gives $s = -K_P/K_D$ (left half plane for positive gains).'
  alpha:
    prompt:
      pt: 'Escrevendo $T(s) = \beta\,T_m(s) + s\,\alpha\,T_m(s)$ com $T_m(s) = \omega_n^2/(s^2 + 2\zeta\omega_n s + \omega_n^2)$, quanto vale $\alpha$?'
      en: 'Writing $T(s) = \beta\,T_m(s) + s\,\alpha\,T_m(s)$ with $T_m(s) = \omega_n^2/(s^2 + 2\zeta\omega_n s + \omega_n^2)$, what is $\alpha$?'
    solution:
      pt: '$\alpha = bK_D/\omega_n^2 = {{value}}$'
      en: '$\alpha = bK_D/\omega_n^2 = {{value}}$'
    mistakes:
      alpha-without-a1:
        pt: '$\alpha = bK_D/\omega_n^2 = (2\zeta\omega_n - a_1)/\omega_n^2$: o amortecimento da planta ($a_1$) não entra no numerador do controlador.'
        en: '$\alpha = bK_D/\omega_n^2 = (2\zeta\omega_n - a_1)/\omega_n^2$: the plant''s damping ($a_1$) is not part of the controller''s numerator.'
      alpha-not-normalized:
        pt: 'Falta dividir por $\omega_n^2$: $T_m$ já tem $\omega_n^2$ no numerador.'
        en: 'Divide by $\omega_n^2$: $T_m$ already has $\omega_n^2$ in its numerator.'
      alpha-inverted:
        pt: 'Invertido: $\alpha = bK_D/\omega_n^2$.'
        en: 'Inverted: $\alpha = bK_D/\omega_n^2$.'
  poles:
    prompt:
      pt: 'Quais são os polos de malha fechada? (use $j$ para a unidade imaginária)'
      en: 'What are the closed-loop poles? (use $j$ for the imaginary unit)'
    solution:
      pt: '$s = {{poles}}$'
      en: '$s = {{poles}}$'
    mistakes:
      open-loop-poles:
        pt: 'Estes são os polos da planta (malha aberta); os de malha fechada são as raízes de $s^2 + 2\zeta\omega_n s + \omega_n^2$.'
        en: 'These are the plant''s (open-loop) poles; the closed-loop ones are the roots of $s^2 + 2\zeta\omega_n s + \omega_n^2$.'
  characteristic:
    prompt:
      pt: 'Qual é o polinômio característico de malha fechada (mônico, em $s$)?'
      en: 'What is the closed-loop characteristic polynomial (monic, in $s$)?'
    solution:
      pt: '$s^2 + (a_1 + bK_D)s + (a_0 + bK_P) = {{value}}$'
      en: '$s^2 + (a_1 + bK_D)s + (a_0 + bK_P) = {{value}}$'
    mistakes:
      open-loop-denominator:
        pt: 'Este é o denominador da planta; em malha fechada some-se o numerador de $P(s)K(s)$.'
        en: 'This is the plant''s denominator; the closed loop adds the numerator of $P(s)K(s)$.'
      char-without-b:
        pt: 'Faltou o ganho $b$ da planta: os ganhos aparecem como $bK_P$ e $bK_D$.'
        en: 'The plant gain $b$ is missing: the gains appear as $bK_P$ and $bK_D$.'
  closed_loop:
    prompt:
      pt: 'Qual é a função de transferência de malha fechada $T(s) = Y(s)/R(s)$?'
      en: 'What is the closed-loop transfer function $T(s) = Y(s)/R(s)$?'
    solution:
      pt: '$T(s) = {{value}}$'
      en: '$T(s) = {{value}}$'
    mistakes:
      tm-without-zero:
        pt: 'Falta o zero do PD: o numerador de $T(s)$ é $b(K_P + K_D s)$, não só $\omega_n^2$.'
        en: 'The PD zero is missing: the numerator of $T(s)$ is $b(K_P + K_D s)$, not just $\omega_n^2$.'
      open-loop:
        pt: 'Esta é a função de malha aberta $P(s)K(s)$; em malha fechada $T = PK/(1 + PK)$.'
        en: 'This is the open-loop function $P(s)K(s)$; the closed loop is $T = PK/(1 + PK)$.'
      numerator-kp-only:
        pt: 'O termo derivativo também aparece no numerador: $b(K_P + K_D s)$.'
        en: 'The derivative term is in the numerator too: $b(K_P + K_D s)$.'
  overshoot:
    prompt:
      pt: 'Pelas fórmulas do sistema de 2ª ordem padrão $T_m(s)$ (sem o zero), qual é o sobressinal máximo, em %?'
      en: 'By the formulas of the standard second-order system $T_m(s)$ (without the zero), what is the maximum overshoot, in %?'
    solution:
      pt: '$M_p = 100\,e^{-\zeta\pi/\sqrt{1-\zeta^2}}\ \% = {{value}}\ \%$ (de $T_m$; o zero de $T$ aumenta o sobressinal)'
      en: '$M_p = 100\,e^{-\zeta\pi/\sqrt{1-\zeta^2}}\ \% = {{value}}\ \%$ (of $T_m$; the zero of $T$ adds overshoot)'
    mistakes:
      fraction-not-percent:
        pt: 'Esse é $M_p$ como fração; a pergunta pede a porcentagem ($100\,M_p$).'
        en: 'That is $M_p$ as a fraction; the question asks for the percentage ($100\,M_p$).'
      overshoot-wrong-formula:
        pt: 'A fórmula é $M_p = e^{-\zeta\pi/\sqrt{1-\zeta^2}}$: faltou $\sqrt{1-\zeta^2}$.'
        en: 'The formula is $M_p = e^{-\zeta\pi/\sqrt{1-\zeta^2}}$: the $\sqrt{1-\zeta^2}$ is missing.'
  peak_time:
    prompt:
      pt: 'Pelas fórmulas de $T_m(s)$, qual é o tempo de pico $t_p$ (s)?'
      en: 'By the formulas of $T_m(s)$, what is the peak time $t_p$ (s)?'
    solution:
      pt: '$t_p = \pi/(\omega_n\sqrt{1-\zeta^2}) = {{value}}$ s'
      en: '$t_p = \pi/(\omega_n\sqrt{1-\zeta^2}) = {{value}}$ s'
    mistakes:
      tp-with-wn:
        pt: 'O tempo de pico é $\pi/\omega_d$ com $\omega_d = \omega_n\sqrt{1-\zeta^2}$, não $\pi/\omega_n$.'
        en: 'The peak time is $\pi/\omega_d$ with $\omega_d = \omega_n\sqrt{1-\zeta^2}$, not $\pi/\omega_n$.'
  settling_time:
    prompt:
      pt: 'Pelas fórmulas de $T_m(s)$, qual é o tempo de acomodação $t_s$ (critério de 2 %, em s)?'
      en: 'By the formulas of $T_m(s)$, what is the settling time $t_s$ (2 % criterion, in s)?'
    solution:
      pt: '$t_s = 4/(\zeta\omega_n) = {{value}}$ s'
      en: '$t_s = 4/(\zeta\omega_n) = {{value}}$ s'
    mistakes:
      ts-4-over-wn:
        pt: 'O tempo de acomodação (2 %) é $t_s = 4/(\zeta\omega_n)$, não $4/\omega_n$.'
        en: 'The (2 %) settling time is $t_s = 4/(\zeta\omega_n)$, not $4/\omega_n$.'
      ts-5-percent:
        pt: '$3/(\zeta\omega_n)$ é o critério de 5 %; pede-se o de 2 %: $t_s = 4/(\zeta\omega_n)$.'
        en: '$3/(\zeta\omega_n)$ is the 5 % criterion; the 2 % one is asked: $t_s = 4/(\zeta\omega_n)$.'
explain:
  specs:
    title:
      pt: 'Das especificações a $\zeta$ e $\omega_n$'
      en: 'From the specs to $\zeta$ and $\omega_n$'
    body_tp:
      pt: |-
        Com $M_p = {{mp}}\,\% = {{mp_fraction}}$:

        $$\zeta = \frac{-\ln M_p}{\sqrt{\pi^2 + \ln^2 M_p}} = {{zeta}}$$

        e, do tempo de pico,

        $$\omega_n = \frac{\pi}{t_p\sqrt{1-\zeta^2}} = {{wn}}$$
      en: |-
        With $M_p = {{mp}}\,\% = {{mp_fraction}}$:

        $$\zeta = \frac{-\ln M_p}{\sqrt{\pi^2 + \ln^2 M_p}} = {{zeta}}$$

        and, from the peak time,

        $$\omega_n = \frac{\pi}{t_p\sqrt{1-\zeta^2}} = {{wn}}$$
    body_ts:
      pt: |-
        Com $M_p = {{mp}}\,\% = {{mp_fraction}}$:

        $$\zeta = \frac{-\ln M_p}{\sqrt{\pi^2 + \ln^2 M_p}} = {{zeta}}$$

        e, do tempo de acomodação (critério de 2 %, $t_s = 4/(\zeta\omega_n)$),

        $$\omega_n = \frac{4}{\zeta\,t_s} = {{wn}}$$
      en: |-
        With $M_p = {{mp}}\,\% = {{mp_fraction}}$:

        $$\zeta = \frac{-\ln M_p}{\sqrt{\pi^2 + \ln^2 M_p}} = {{zeta}}$$

        and, from the settling time (2 % criterion, $t_s = 4/(\zeta\omega_n)$),

        $$\omega_n = \frac{4}{\zeta\,t_s} = {{wn}}$$
  closed_loop:
    title:
      pt: 'Malha fechada'
      en: 'Closed loop'
    body:
      pt: |-
        Com $K(s) = K_P + K_D s$ e realimentação unitária ($P(s) = b/(s^2 + a_1 s + a_0)$ com ${{coefficients}}$):

        $$T(s) = \frac{P(s)K(s)}{1 + P(s)K(s)} = \frac{b(K_P + K_D s)}{s^2 + (a_1 + bK_D)s + (a_0 + bK_P)}$$
      en: |-
        With $K(s) = K_P + K_D s$ and unity feedback ($P(s) = b/(s^2 + a_1 s + a_0)$ with ${{coefficients}}$):

        $$T(s) = \frac{P(s)K(s)}{1 + P(s)K(s)} = \frac{b(K_P + K_D s)}{s^2 + (a_1 + bK_D)s + (a_0 + bK_P)}$$
  from_gains:
    title:
      pt: '$\zeta$ e $\omega_n$ a partir dos ganhos'
      en: '$\zeta$ and $\omega_n$ from the gains'
    body:
      pt: |-
        Comparando $s^2 + (a_1 + bK_D)s + (a_0 + bK_P)$ com $s^2 + 2\zeta\omega_n s + \omega_n^2$:

        $$\omega_n = \sqrt{a_0 + bK_P} = {{wn}}, \qquad \zeta = \frac{a_1 + bK_D}{2\omega_n} = {{zeta}}$$
      en: |-
        Comparing $s^2 + (a_1 + bK_D)s + (a_0 + bK_P)$ with $s^2 + 2\zeta\omega_n s + \omega_n^2$:

        $$\omega_n = \sqrt{a_0 + bK_P} = {{wn}}, \qquad \zeta = \frac{a_1 + bK_D}{2\omega_n} = {{zeta}}$$
  negative_gain:
    title:
      pt: 'Um ganho negativo'
      en: 'A negative gain'
    body:
      pt: '{{why}}. Os polos ficam onde se pediu, mas o controlador realimenta com o sinal trocado nessa ação: a planta já tem mais amortecimento (ou rigidez) do que a especificação pede.'
      en: '{{why}}. The poles are where they were asked, but the controller feeds that action back with the opposite sign: the plant already has more damping (or stiffness) than the specification asks for.'
  matching:
    title:
      pt: 'Igualando os coeficientes'
      en: 'Matching the coefficients'
    body:
      pt: |-
        Igualando o denominador a $s^2 + 2\zeta\omega_n s + \omega_n^2$:

        $$a_1 + bK_D = 2\zeta\omega_n, \qquad a_0 + bK_P = \omega_n^2$$

        $$K_P = \frac{\omega_n^2 - a_0}{b} = {{kp}}, \qquad K_D = \frac{2\zeta\omega_n - a_1}{b} = {{kd}}$$

        São duas equações lineares em duas incógnitas: o projeto é único — qualquer PD que ponha os polos de malha fechada nesses lugares tem exatamente estes ganhos.
      en: |-
        Matching the denominator with $s^2 + 2\zeta\omega_n s + \omega_n^2$:

        $$a_1 + bK_D = 2\zeta\omega_n, \qquad a_0 + bK_P = \omega_n^2$$

        $$K_P = \frac{\omega_n^2 - a_0}{b} = {{kp}}, \qquad K_D = \frac{2\zeta\omega_n - a_1}{b} = {{kd}}$$

        Two linear equations in two unknowns: the design is unique — any PD that puts the closed-loop poles there has exactly these gains.
  zero:
    title:
      pt: 'Zero de malha fechada'
      en: 'Closed-loop zero'
    body:
      pt: |-
        O numerador $b(K_P + K_D s)$ se anula em

        $$s = -\frac{K_P}{K_D} = {{zero}}$$
      en: |-
        The numerator $b(K_P + K_D s)$ vanishes at

        $$s = -\frac{K_P}{K_D} = {{zero}}$$
  decomposition:
    title:
      pt: '$T = \beta T_m + s\alpha T_m$'
      en: '$T = \beta T_m + s\alpha T_m$'
    body:
      pt: |-
        Com $T_m(s) = \omega_n^2/(s^2 + 2\zeta\omega_n s + \omega_n^2)$,

        $$T(s) = \beta\,T_m(s) + s\,\alpha\,T_m(s), \qquad \alpha = \frac{bK_D}{\omega_n^2} = {{alpha}}, \quad \beta = \frac{bK_P}{\omega_n^2} = {{beta}}$$

        O termo $s\,\alpha\,T_m$ (a derivada da resposta de $T_m$) antecipa a resposta e aumenta o sobressinal em relação a $T_m$.
      en: |-
        With $T_m(s) = \omega_n^2/(s^2 + 2\zeta\omega_n s + \omega_n^2)$,

        $$T(s) = \beta\,T_m(s) + s\,\alpha\,T_m(s), \qquad \alpha = \frac{bK_D}{\omega_n^2} = {{alpha}}, \quad \beta = \frac{bK_P}{\omega_n^2} = {{beta}}$$

        The term $s\,\alpha\,T_m$ (the derivative of $T_m$'s response) speeds the response up and adds overshoot compared with $T_m$.
  poles:
    title:
      pt: 'Polos e zero'
      en: 'Poles and zero'
    body:
      pt: 'Polos de malha fechada: $s = {{poles}}$.'
      en: 'Closed-loop poles: $s = {{poles}}$.'
    body_zero:
      pt: 'Polos de malha fechada: $s = {{poles}}$; zero: $s = {{zero}}$.'
      en: 'Closed-loop poles: $s = {{poles}}$; zero: $s = {{zero}}$.'
figures:
  step:
    pt: 'Resposta ao degrau unitário de $T(s)$ (com o zero) e de $T_m(s)$ (sem o zero).'
    en: 'Unit-step response of $T(s)$ (with the zero) and of $T_m(s)$ (without the zero).'
  pz:
    pt: 'Polos (×) e zero (○) de malha fechada.'
    en: 'Closed-loop poles (×) and zero (○).'
