# The words of `exgen solve`'s text reports, per language (read once, on first use).
table:
  en: Routh table
  pt: Tabela de Routh
first:
  en: First column
  pt: Primeira coluna
changes:
  en: Sign changes in the first column
  pt: Mudanças de sinal na primeira coluna
rhp:
  en: Roots in the right half plane
  pt: Raízes no semiplano direito
jw:
  en: Roots on the imaginary axis
  pt: Raízes no eixo imaginário
lhp:
  en: Roots in the left half plane
  pt: Raízes no semiplano esquerdo
stable:
  en: stable
  pt: estável
marginal:
  en: marginally stable
  pt: marginalmente estável
unstable:
  en: unstable
  pt: instável
conclusion:
  en: 'Conclusion: the system is'
  pt: 'Conclusão: o sistema é'
eps:
  en: zero first element replaced by ε (signs as ε → 0⁺)
  pt: primeiro elemento nulo substituído por ε (sinais com ε → 0⁺)
aux:
  en: 'row of zeros: replaced by the derivative of the auxiliary polynomial'
  pt: 'linha nula: substituída pela derivada do polinômio auxiliar'
auxpoly:
  en: Auxiliary polynomial
  pt: Polinômio auxiliar
its_roots:
  en: its roots (also roots of the polynomial)
  pt: suas raízes (também raízes do polinômio)
origin:
  en: roots at s = 0 factored out first
  pt: raízes em s = 0 eliminadas antes
range:
  en: Every root in the open left half plane for
  pt: Todas as raízes no semiplano esquerdo aberto para
critical:
  en: Critical values (roots cross the imaginary axis)
  pt: Valores críticos (raízes cruzam o eixo imaginário)
regions:
  en: Roots in the right half plane by interval
  pt: Raízes no semiplano direito por intervalo
empty:
  en: no value
  pt: nenhum valor
input:
  en: input
  pt: entrada
type_HG:
  en: type of H·G
  pt: tipo de H·G
limit:
  en: limit taken
  pt: limite calculado
stable_loop:
  en: stable closed loop
  pt: malha fechada estável
zero:
  en: closed-loop zero
  pt: zero de malha fechada
poles:
  en: closed-loop poles
  pt: polos de malha fechada
characteristic:
  en: characteristic polynomial
  pt: polinômio característico
rejected:
  en: rejected
  pt: rejeitados
none:
  en: none
  pt: nenhum
assumed:
  en: stability conditions assumed
  pt: condições de estabilidade supostas
no_value:
  en: no value (see below)
  pt: sem valor (ver abaixo)
word_yes:
  en: 'yes'
  pt: sim
word_no:
  en: 'no'
  pt: não
depends:
  en: depends on the parameters
  pt: depende dos parâmetros
stable_for:
  en: Closed loop stable for
  pt: Malha fechada estável para
stable_for_none:
  en: No value of {K} makes the closed loop stable
  pt: Nenhum valor de {K} torna a malha fechada estável
drops:
  en: Values where the leading coefficient vanishes (the degree drops)
  pt: Valores em que o coeficiente dominante se anula (o grau cai)
drop:
  en: 'the degree drops to {n}: p(s) = {poly}, {what};'
  pt: 'o grau cai para {n}: p(s) = {poly}, {what};'
drop_roots:
  en: every root in the open left half plane (Routh)
  pt: todas as raízes no semiplano esquerdo aberto (Routh)
drop_not:
  en: not every root in the open left half plane (Routh)
  pt: nem todas as raízes no semiplano esquerdo aberto (Routh)
drop_constant:
  en: a nonzero constant (no roots, none outside the open left half plane)
  pt: uma constante não nula (sem raízes, nenhuma fora do semiplano esquerdo aberto)
drop_in:
  en: '{K} = {value} is in the set.'
  pt: '{K} = {value} pertence ao conjunto.'
drop_out:
  en: '{K} = {value} is not in the set.'
  pt: '{K} = {value} não pertence ao conjunto.'
