# Texts of the kind actions (exgen/kinds/actions.py): see exgen/kinds/kit/text.py
description:
  pt: 'Efeito das ações P, PI, PD e PID numa planta de 2ª ordem: ramo direto, malha fechada, ordem, tipo, zeros acrescentados, erro estacionário à rampa'
  en: 'Effect of P, PI, PD and PID actions on a second-order plant: forward path, closed loop, order, type, added zeros, steady-state ramp error'
questions:
  forward:
    pt: 'função de transferência do ramo direto G(s) = K(s)P(s)'
    en: 'forward-path transfer function G(s) = K(s)P(s)'
  closed_loop:
    pt: 'função de transferência de malha fechada T(s)'
    en: 'closed-loop transfer function T(s)'
  characteristic:
    pt: 'polinômio característico de malha fechada'
    en: 'closed-loop characteristic polynomial'
  order:
    pt: 'ordem do sistema em malha fechada (inteiro)'
    en: 'order of the closed loop (integer)'
  type:
    pt: 'tipo do sistema (de G = KP, inteiro)'
    en: 'system type (of G = KP, integer)'
  zeros:
    pt: 'zeros acrescentados pelo controlador (lista; expressão para PI/PD simbólicos)'
    en: 'zeros added by the controller (list; an expression for symbolic PI/PD)'
  zero_count:
    pt: 'número de zeros acrescentados (inteiro)'
    en: 'number of added zeros (integer)'
  ess_ramp:
    pt: 'erro estacionário à rampa unitária'
    en: 'steady-state error to a unit ramp'
  ess_step:
    pt: 'erro estacionário ao degrau unitário'
    en: 'steady-state error to a unit step'
context:
  plant:
    pt: 'LaTeX da planta P(s)'
    en: 'LaTeX of the plant P(s)'
  controller:
    pt: 'LaTeX de K(s)'
    en: 'LaTeX of K(s)'
  controller_name:
    pt: 'nome da ação de controle'
    en: 'name of the control action'
  action:
    pt: 'sigla: P, PI, PD ou PID'
    en: 'acronym: P, PI, PD or PID'
  KP:
    pt: 'LaTeX de K_P'
    en: 'LaTeX of K_P'
  KI:
    pt: 'LaTeX de K_I'
    en: 'LaTeX of K_I'
  KD:
    pt: 'LaTeX de K_D'
    en: 'LaTeX of K_D'
  gains:
    pt: 'LaTeX dos ganhos numéricos (ex.: K_P = 2,\ K_I = 1)'
    en: 'LaTeX of the numeric gains (e.g. K_P = 2,\ K_I = 1)'
controller_names:
  P:
    pt: 'proporcional (P)'
    en: 'proportional (P)'
  PI:
    pt: 'proporcional-integral (PI)'
    en: 'proportional-integral (PI)'
  PD:
    pt: 'proporcional-derivativa (PD)'
    en: 'proportional-derivative (PD)'
  PID:
    pt: 'proporcional-integral-derivativa (PID)'
    en: 'proportional-integral-derivative (PID)'
ask:
  forward:
    prompt:
      pt: 'Qual é a função de transferência do ramo direto $G(s) = K(s)P(s)$?'
      en: 'What is the forward-path transfer function $G(s) = K(s)P(s)$?'
    mistakes:
      missing-integrator:
        pt: 'Faltou o integrador: $K_I/s$ põe um polo em $s = 0$ no ramo direto, $K(s) = (\ldots)/s$.'
        en: 'The integrator is missing: $K_I/s$ puts a pole at $s = 0$ in the forward path, $K(s) = (\ldots)/s$.'
      pd-swapped:
        pt: 'Os ganhos estão trocados: $K(s) = K_P + K_D s$.'
        en: 'The gains are swapped: $K(s) = K_P + K_D s$.'
      pi-swapped:
        pt: 'Os ganhos estão trocados: $K(s) = (K_P s + K_I)/s$.'
        en: 'The gains are swapped: $K(s) = (K_P s + K_I)/s$.'
      closed-instead-of-forward:
        pt: 'Esta é a malha fechada $T = G/(1+G)$; o ramo direto é só $G(s) = K(s)P(s)$.'
        en: 'This is the closed loop $T = G/(1+G)$; the forward path is just $G(s) = K(s)P(s)$.'
  closed_loop:
    prompt:
      pt: 'Qual é a função de transferência de malha fechada $T(s) = Y(s)/R(s)$?'
      en: 'What is the closed-loop transfer function $T(s) = Y(s)/R(s)$?'
    mistakes:
      open-loop:
        pt: 'Este é o ramo direto $G(s)$; em malha fechada com realimentação unitária, $T = G/(1 + G)$.'
        en: 'This is the forward path $G(s)$; with unity feedback the closed loop is $T = G/(1 + G)$.'
      positive-feedback:
        pt: 'Sinal errado: a realimentação é negativa, $T = G/(1 + G)$, não $G/(1 - G)$.'
        en: 'Wrong sign: the feedback is negative, $T = G/(1 + G)$, not $G/(1 - G)$.'
      error-tf:
        pt: 'Essa é a função do erro $E/R = 1/(1 + G)$; pede-se $Y/R = G/(1 + G)$.'
        en: 'That is the error function $E/R = 1/(1 + G)$; $Y/R = G/(1 + G)$ is asked.'
  characteristic:
    prompt:
      pt: 'Qual é o polinômio característico de malha fechada?'
      en: 'What is the closed-loop characteristic polynomial?'
    mistakes:
      open-loop-denominator:
        pt: 'Este é o denominador de $G(s)$; o de malha fechada é $\text{den}(G) + \text{num}(G)$.'
        en: 'This is the denominator of $G(s)$; the closed-loop one is $\text{den}(G) + \text{num}(G)$.'
      char-sign:
        pt: 'Sinal errado: $1 + G(s) = 0$ dá $\text{den}(G) + \text{num}(G) = 0$.'
        en: 'Wrong sign: $1 + G(s) = 0$ gives $\text{den}(G) + \text{num}(G) = 0$.'
  order:
    prompt:
      pt: 'Qual é a ordem do sistema em malha fechada?'
      en: 'What is the order of the closed-loop system?'
    solution:
      pt: 'Ordem {{order}} (grau do polinômio característico).'
      en: 'Order {{order}} (degree of the characteristic polynomial).'
    mistakes:
      order-unchanged:
        pt: 'O integrador do {{kind}} acrescenta um polo em $s = 0$: a ordem passa de 2 para 3.'
        en: 'The integrator of the {{kind}} adds a pole at $s = 0$: the order goes from 2 to 3.'
      pid-order-plus-two:
        pt: 'O PID acrescenta dois zeros, mas um só polo (em $s = 0$): a ordem sobe de 1.'
        en: 'The PID adds two zeros but a single pole (at $s = 0$): the order goes up by 1.'
      pd-order-plus-one:
        pt: 'O PD acrescenta um zero, nenhum polo: a ordem não muda.'
        en: 'The PD adds a zero and no pole: the order does not change.'
  type:
    prompt:
      pt: 'Qual é o tipo do sistema (número de polos de $G(s) = K(s)P(s)$ em $s = 0$)?'
      en: 'What is the system type (number of poles of $G(s) = K(s)P(s)$ at $s = 0$)?'
    solution:
      pt: 'Tipo {{type}}.'
      en: 'Type {{type}}.'
    mistakes:
      type-unchanged:
        pt: 'O integrador do controlador ($K_I/s$) é um polo em $s = 0$ no ramo direto: o tipo aumenta em 1.'
        en: 'The controller''s integrator ($K_I/s$) is a pole at $s = 0$ in the forward path: the type goes up by 1.'
      type-plus-one:
        pt: 'A ação {{kind}} não tem integrador: o tipo de $G = KP$ é o da planta.'
        en: 'The {{kind}} action has no integrator: the type of $G = KP$ is the plant''s.'
  zeros:
    prompt_symbolic:
      pt: 'Onde fica o zero acrescentado pelo controlador?'
      en: 'Where is the zero added by the controller?'
    prompt:
      pt: 'Quais zeros o controlador acrescenta? (lista; use $j$ para a unidade imaginária; escreva `nenhum` se não houver)'
      en: 'Which zeros does the controller add? (a list; use $j$ for the imaginary unit; write `none` if there is none)'
    solution_none:
      pt: 'Nenhum.'
      en: 'None.'
    mistakes:
      zero-inverted:
        pt: 'Invertido: o zero é a raiz do numerador de $K(s)$.'
        en: 'Inverted: the zero is the root of the numerator of $K(s)$.'
      zero-sign:
        pt: 'Sinal errado: o zero fica no semiplano esquerdo para ganhos positivos.'
        en: 'Wrong sign: the zero is in the left half plane for positive gains.'
      zeros-inverted:
        PI:
          pt: 'Invertido: os zeros são as raízes do numerador de $K(s)$ ($K_P s + K_I = 0$).'
          en: 'Inverted: the zeros are the roots of the numerator of $K(s)$ ($K_P s + K_I = 0$).'
        PD:
          pt: 'Invertido: os zeros são as raízes do numerador de $K(s)$ ($K_D s + K_P = 0$).'
          en: 'Inverted: the zeros are the roots of the numerator of $K(s)$ ($K_D s + K_P = 0$).'
        PID:
          pt: 'Invertido: os zeros são as raízes do numerador de $K(s)$ ($K_D s^2 + K_P s + K_I = 0$).'
          en: 'Inverted: the zeros are the roots of the numerator of $K(s)$ ($K_D s^2 + K_P s + K_I = 0$).'
  zero_count:
    prompt:
      pt: 'Quantos zeros o controlador acrescenta?'
      en: 'How many zeros does the controller add?'
    solution:
      pt: '{{count}} (grau do numerador de $K(s)$).'
      en: '{{count}} (degree of the numerator of $K(s)$).'
    mistakes:
      pid-one-zero:
        pt: 'O numerador $K_D s^2 + K_P s + K_I$ é de 2º grau: dois zeros.'
        en: 'The numerator $K_D s^2 + K_P s + K_I$ is of second degree: two zeros.'
      no-zero:
        pt: 'O numerador de $K(s)$ do {{kind}} é de 1º grau: um zero.'
        en: 'The numerator of the {{kind}}''s $K(s)$ is of first degree: one zero.'
  ess_ramp:
    prompt:
      pt: 'Qual é o erro estacionário $e_{ss}$ para uma entrada rampa unitária?'
      en: 'What is the steady-state error $e_{ss}$ to a unit ramp?'
    prompt_symbolic:
      pt: 'Qual é o erro estacionário $e_{ss}$ para uma entrada rampa unitária (supondo a malha estável)?'
      en: 'What is the steady-state error $e_{ss}$ to a unit ramp (assuming a stable loop)?'
    solution:
      pt: '$K_v = \lim_{s\to 0} sG(s) = {{Kv}}$, $e_{ss} = 1/K_v = {{e}}$'
      en: '$K_v = \lim_{s\to 0} sG(s) = {{Kv}}$, $e_{ss} = 1/K_v = {{e}}$'
    mistakes:
      without-wn2:
        pt: 'Falta o fator da planta: $K_v = \lim_{s\to 0} sG(s) = bK_I/a_0$ (nas notas, $K_I/\omega_n^2$), logo $e_{ss} = \omega_n^2/K_I$.'
        en: 'The plant''s factor is missing: $K_v = \lim_{s\to 0} sG(s) = bK_I/a_0$ (in the notes, $K_I/\omega_n^2$), so $e_{ss} = \omega_n^2/K_I$.'
      ramp-error-zero:
        pt: 'Com um integrador o sistema é do tipo 1: o erro à rampa é finito, não nulo (nulo seria para o tipo 2).'
        en: 'With one integrator the system is of type 1: the ramp error is finite, not zero (zero needs type 2).'
      ramp-kd:
        pt: '$K_v = \lim_{s\to 0} sG(s)$: em $s = 0$ o termo $K_D s$ some e fica $K_P$.'
        en: '$K_v = \lim_{s\to 0} sG(s)$: at $s = 0$ the term $K_D s$ vanishes, leaving $K_P$.'
      ramp-1-over-1-plus-kv:
        pt: 'A fórmula $1/(1 + K)$ é a do degrau (com $K_p$); à rampa, $e_{ss} = 1/K_v$.'
        en: '$1/(1 + K)$ is the step formula (with $K_p$); for a ramp, $e_{ss} = 1/K_v$.'
      ramp-kv:
        pt: 'Invertido: $e_{ss} = 1/K_v$.'
        en: 'Inverted: $e_{ss} = 1/K_v$.'
      ramp-finite-type0:
        pt: 'O sistema é do tipo 0: o erro à rampa cresce sem limite ($e_{ss} = \infty$).'
        en: 'The system is of type 0: the ramp error grows without bound ($e_{ss} = \infty$).'
  ess_step:
    prompt:
      pt: 'Qual é o erro estacionário $e_{ss}$ para um degrau unitário?'
      en: 'What is the steady-state error $e_{ss}$ to a unit step?'
    prompt_symbolic:
      pt: 'Qual é o erro estacionário $e_{ss}$ para um degrau unitário (supondo a malha estável)?'
      en: 'What is the steady-state error $e_{ss}$ to a unit step (assuming a stable loop)?'
    solution:
      pt: '$K_p = {{Kp}}$, $e_{ss} = 1/(1 + K_p) = {{e}}$'
      en: '$K_p = {{Kp}}$, $e_{ss} = 1/(1 + K_p) = {{e}}$'
    mistakes:
      integrator-ignored:
        pt: 'O integrador torna o sistema do tipo 1: o erro ao degrau é nulo.'
        en: 'The integrator makes the system type 1: the step error is zero.'
      step-1-over-kp:
        pt: 'Ao degrau, $e_{ss} = 1/(1 + K_p)$, não $1/K_p$.'
        en: 'For a step, $e_{ss} = 1/(1 + K_p)$, not $1/K_p$.'
explain:
  never_stable:
    title:
      pt: 'Estabilidade'
      en: 'Stability'
    body:
      pt: 'A malha fechada não é estável para nenhum valor dos parâmetros: {{why}}. Não há regime permanente (nem erro estacionário).'
      en: 'The closed loop is not stable for any value of the parameters: {{why}}. There is no steady state (and no steady-state error).'
  forward:
    title:
      pt: 'Ramo direto'
      en: 'Forward path'
  closed_loop:
    title:
      pt: 'Malha fechada'
      en: 'Closed loop'
    body:
      pt: |-
        $$T(s) = \frac{G(s)}{1 + G(s)} = {{T}}$$

        O polinômio característico ${{delta}}$ tem grau {{order}}: o sistema em malha fechada é de ordem {{order}} (a planta é de ordem 2).
      en: |-
        $$T(s) = \frac{G(s)}{1 + G(s)} = {{T}}$$

        The characteristic polynomial ${{delta}}$ has degree {{order}}: the closed loop is of order {{order}} (the plant is of order 2).
  type_zeros:
    title:
      pt: 'Tipo e zeros'
      en: 'Type and zeros'
    body:
      pt: '$G(s)$ tem {{type}} polo{{type_plural}} em $s = 0$: sistema do tipo {{type}}. O controlador {{zeros}}.'
      en: '$G(s)$ has {{type}} pole{{type_plural}} at $s = 0$: a type-{{type}} system. The controller {{zeros}}.'
    no_zero:
      pt: 'não acrescenta zeros'
      en: 'adds no zero'
    zeros_at:
      pt: 'acrescenta {{added}} zero{{plural}} em $s = {{zeros}}$'
      en: 'adds {{added}} zero{{plural}} at $s = {{zeros}}$'
    zeros_of:
      pt: 'acrescenta {{added}} zero{{plural}} (raízes de ${{roots_of}}$)'
      en: 'adds {{added}} zero{{plural}} (roots of ${{roots_of}}$)'
  ramp:
    title:
      pt: 'Erro estacionário à rampa'
      en: 'Steady-state error to a ramp'
    body:
      pt: '$E(s) = R(s)/(1 + G(s))$ e, para a rampa unitária, $K_v = \lim_{s \to 0} sG(s) = {{Kv}}$.{{condition}} $$e_{ss} = \lim_{s\to 0} sE(s) = \frac{1}{K_v} = {{e}}$$'
      en: '$E(s) = R(s)/(1 + G(s))$ and, for a unit ramp, $K_v = \lim_{s \to 0} sG(s) = {{Kv}}$.{{condition}} $$e_{ss} = \lim_{s\to 0} sE(s) = \frac{1}{K_v} = {{e}}$$'
    assuming_stable:
      pt: ' Supondo a malha estável (Routh: ${{conditions}}$),'
      en: ' Assuming the loop is stable (Routh: ${{conditions}}$),'
  poles:
    title:
      pt: 'Polos e zeros de malha fechada'
      en: 'Closed-loop poles and zeros'
    body:
      pt: 'Os zeros de $T(s)$ são os de $G(s)$: os do controlador (e os da planta, que não tem).'
      en: 'The zeros of $T(s)$ are those of $G(s)$: the controller''s (the plant has none).'
figures:
  ramp:
    pt: 'Resposta à rampa unitária; o erro estacionário está marcado.'
    en: 'Unit-ramp response; the steady-state error is marked.'
  pz:
    pt: 'Polos (×) e zeros (○) de malha fechada.'
    en: 'Closed-loop poles (×) and zeros (○).'
