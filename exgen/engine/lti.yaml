# The explanations of the steady-state analysis (Reason texts), per language (read once, on first use).
inputs:
  step:
    pt: degrau unitário
    en: unit step
  ramp:
    pt: rampa unitária
    en: unit ramp
  parabola:
    pt: parábola unitária (t²/2)
    en: unit parabola (t²/2)
signals:
  e_ss:
    pt: e(t) = r(t) − z(t)
    en: e(t) = r(t) − z(t)
    X: E(s)
  e_y_ss:
    pt: ê(t) = r̂(t) − y(t)
    en: ê(t) = r̂(t) − y(t)
    X: Ê(s)
  y_ss:
    pt: y(t)
    en: y(t)
    X: Y(s)
assume:
  pt: ' (supondo a malha estável)'
  en: ' (assuming the loop is stable)'
stability:
  stable:
    pt: 'malha fechada estável: todos os polos no semiplano esquerdo aberto'
    en: 'closed loop stable: every pole in the open left half plane'
  marginal:
    pt: malha fechada marginalmente estável ({jw} polo(s) simples no eixo imaginário)
    en: closed loop marginally stable ({jw} simple pole(s) on the imaginary axis)
  unstable-sign:
    pt: malha fechada instável (primeira coluna de Routh com troca de sinal)
    en: closed loop unstable (sign change in the Routh first column)
  unstable:
    pt: malha fechada instável ({rhp} polo(s) no semiplano direito, {jw} no eixo imaginário)
    en: closed loop unstable ({rhp} pole(s) in the right half plane, {jw} on the imaginary axis)
  never-stable:
    pt: 'malha fechada não é estável para nenhum valor dos parâmetros: {why}'
    en: 'closed loop not stable for any value of the parameters: {why}'
  unstable-hidden:
    pt: 'malha fechada internamente instável ({rhp} polo(s) no semiplano direito, {jw} no eixo imaginário): o(s) modo(s) de {modes} = 0 se cancela(m) entre G e H (modo oculto), embora 1 + HG sozinho seja estável'
    en: 'closed loop internally unstable ({rhp} pole(s) in the right half plane, {jw} on the imaginary axis): the mode(s) of {modes} = 0 cancel between G and H (a hidden mode), although 1 + HG alone is stable'
  marginal-hidden:
    pt: 'malha fechada internamente marginalmente estável ({jw} polo(s) simples no eixo imaginário): o(s) modo(s) de {modes} = 0 se cancela(m) entre G e H (modo oculto), embora 1 + HG sozinho seja estável'
    en: 'closed loop internally marginally stable ({jw} simple pole(s) on the imaginary axis): the mode(s) of {modes} = 0 cancel between G and H (a hidden mode), although 1 + HG alone is stable'
  conditional:
    pt: 'parâmetros simbólicos: estabilidade depende das condições de Routh; valores supõem malha estável'
    en: 'symbolic parameters: stability depends on the Routh conditions; values assume a stable loop'
never:
  origin:
    pt: o termo independente do polinômio característico é identicamente nulo (polo em s = 0 para todo valor)
    en: the constant term of the characteristic polynomial is identically zero (a pole at s = 0 for every value)
  missing-term:
    pt: falta o termo em {term} no polinômio característico (coeficiente identicamente nulo), e a estabilidade exige todos os coeficientes não nulos e de mesmo sinal
    en: the characteristic polynomial has no {term} term (its coefficient is identically zero), and stability needs every coefficient nonzero with one sign
  opposite-signs:
    pt: os coeficientes de {ti} ({a}) e de {tj} ({b}) nunca têm o mesmo sinal, e a estabilidade exige todos os coeficientes não nulos e de mesmo sinal
    en: the coefficients of {ti} ({a}) and {tj} ({b}) never have the same sign, and stability needs every coefficient nonzero with one sign
  table:
    pt: para todo valor a tabela de Routh tem um zero na primeira coluna ou uma linha nula (polo em s = 0, raízes simétricas em relação à origem ou no eixo)
    en: for every value the Routh table has a zero in the first column or a row of zeros (a pole at s = 0, roots symmetric about the origin or on the axis)
  first-column:
    pt: a primeira coluna de Routh tem entradas numéricas de sinais opostos
    en: the Routh first column has numeric entries of opposite signs
  empty-range:
    pt: o conjunto dos valores de {K} com todos os polos no semiplano esquerdo aberto é vazio (faixa de estabilidade exata de Routh)
    en: the set of values of {K} with every pole in the open left half plane is empty (exact Routh stability range)
values:
  final-value:
    pt: 'teorema do valor final: lim s→0 s·{X} = {value}{assume}'
    en: 'final value theorem: lim s→0 s·{X} = {value}{assume}'
  unbounded:
    pt: '{sig} cresce sem limite para {inp}: s·{X} tem polo em s = 0{assume}'
    en: '{sig} grows without bound for a {inp}: s·{X} has a pole at s = 0{assume}'
  unstable:
    pt: 'malha fechada instável: {sig} não converge (ilimitado); o teorema do valor final não se aplica'
    en: 'closed loop unstable: {sig} is unbounded; the final value theorem does not apply'
  sign-depends:
    pt: '{sig} cresce sem limite para {inp} (s·{X} tem polo em s = 0), com sinal que depende dos parâmetros: +∞ para {pos}, −∞ para {neg}{assume}'
    en: '{sig} grows without bound for a {inp} (s·{X} has a pole at s = 0), with a sign that depends on the parameters: +∞ for {pos}, −∞ for {neg}{assume}'
  never-stable:
    pt: 'malha fechada não é estável para nenhum valor dos parâmetros: {sig} não tem regime permanente; o teorema do valor final não se aplica'
    en: 'closed loop not stable for any value of the parameters: {sig} has no steady state; the final value theorem does not apply'
  unstable-hidden:
    pt: 'malha internamente instável: o modo oculto de {modes} = 0 cresce a partir de qualquer condição inicial ou perturbação, então {sig} não tem regime permanente; só a função de transferência da entrada (de polos estáveis) daria lim s→0 s·{X} = {value}'
    en: 'internally unstable loop: the hidden mode of {modes} = 0 grows from any initial condition or disturbance, so {sig} has no steady state; the transfer function from the input alone (stable poles) would give lim s→0 s·{X} = {value}'
  marginal-hidden:
    pt: 'malha internamente marginalmente estável: o modo oculto de {modes} = 0 não decai, então {sig} não converge; só a função de transferência da entrada (de polos estáveis) daria lim s→0 s·{X} = {value}'
    en: 'internally marginally stable loop: the hidden mode of {modes} = 0 does not decay, so {sig} does not settle; the transfer function from the input alone (stable poles) would give lim s→0 s·{X} = {value}'
  marginal:
    pt: 'malha fechada marginalmente estável: {sig} não converge (oscila); valor final indefinido'
    en: 'closed loop marginally stable: {sig} does not settle; the final value is undefined'
  prefilter:
    pt: 'F(s) tem polos fora do semiplano esquerdo (exceto s = 0): {sig} não converge'
    en: 'F(s) has poles outside the left half plane (other than s = 0): {sig} does not settle'
