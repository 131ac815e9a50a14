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
  not-stable:
    pt: malha fechada nunca estável (para todo valor dos parâmetros há polo em s = 0 ou raízes simétricas / no eixo)
    en: closed loop never stable (for every parameter value there is a pole at s = 0 or a root pair symmetric about the origin / on the axis)
  conditional:
    pt: 'parâmetros simbólicos: estabilidade depende das condições de Routh; valores supõem malha estável'
    en: 'symbolic parameters: stability depends on the Routh conditions; values assume a stable loop'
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
  not-stable:
    pt: 'malha fechada nunca estável: {sig} não converge; o teorema do valor final não se aplica'
    en: 'closed loop never stable: {sig} does not settle; the final value theorem does not apply'
  marginal:
    pt: 'malha fechada marginalmente estável: {sig} não converge (oscila); valor final indefinido'
    en: 'closed loop marginally stable: {sig} does not settle; the final value is undefined'
  prefilter:
    pt: 'F(s) tem polos fora do semiplano esquerdo (exceto s = 0): {sig} não converge'
    en: 'F(s) has poles outside the left half plane (other than s = 0): {sig} does not settle'
