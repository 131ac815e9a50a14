# Texts of the kind routh (exgen/kinds/routh.py): see exgen/kinds/kit/text.py
description:
  pt: 'Critério de Routh-Hurwitz: faixa de K para estabilidade (uniões), ganho crítico e frequência de oscilação, tabela de Routh; raízes no semiplano direito e no eixo imaginário de um polinômio numérico, casos especiais I e II'
  en: 'Routh-Hurwitz criterion: the stability range of K (unions), critical gain and oscillation frequency, the Routh table; roots in the right half plane and on the imaginary axis of a numeric polynomial, special cases I and II'
questions:
  char_poly:
    pt: 'o polinômio característico de 1 + K·G(s)·H(s) = 0 (a menos de uma constante)'
    en: 'the characteristic polynomial of 1 + K·G(s)·H(s) = 0 (up to a constant)'
  range:
    pt: 'o conjunto de K para o qual a malha fechada é estável (uniões permitidas)'
    en: 'the set of K for which the closed loop is stable (unions allowed)'
  critical_gain:
    pt: 'o ganho crítico K* (raízes sobre o eixo imaginário)'
    en: 'the critical gain K* (roots on the imaginary axis)'
  omega:
    pt: 'a frequência de oscilação no ganho crítico (polinômio auxiliar), em rad/s'
    en: 'the oscillation frequency at the critical gain (auxiliary polynomial), in rad/s'
  table:
    pt: 'a tabela de Routh (em K, ou com ε para um polinômio numérico)'
    en: 'the Routh table (in K, or with ε for a numeric polynomial)'
  rhp:
    pt: 'número de raízes no semiplano direito (polinômio numérico)'
    en: 'number of roots in the right half plane (numeric polynomial)'
  jw:
    pt: 'número de raízes sobre o eixo imaginário, s = 0 incluído (polinômio numérico)'
    en: 'number of roots on the imaginary axis, s = 0 included (numeric polynomial)'
  lhp:
    pt: 'número de raízes no semiplano esquerdo (polinômio numérico)'
    en: 'number of roots in the left half plane (numeric polynomial)'
  verdict:
    pt: 'estável, marginalmente estável ou instável (polinômio numérico)'
    en: 'stable, marginally stable or unstable (numeric polynomial)'
  special_case:
    pt: 'qual caso especial ocorre na tabela: nenhum, I ou II (polinômio numérico)'
    en: 'which special case occurs in the table: none, I or II (numeric polynomial)'
context:
  G:
    pt: 'G(s) em LaTeX (sem o ganho K)'
    en: 'G(s) in LaTeX (without the gain K)'
  H:
    pt: 'H(s) em LaTeX (1 sem sensor)'
    en: 'H(s) in LaTeX (1 without a sensor)'
  loop:
    pt: 'K·G(s)·H(s) em LaTeX'
    en: 'K·G(s)·H(s) in LaTeX'
  poly:
    pt: 'o polinômio característico em LaTeX (potências de s decrescentes)'
    en: 'the characteristic polynomial in LaTeX (descending powers of s)'
  equation:
    pt: 'a equação característica em LaTeX (polinômio = 0)'
    en: 'the characteristic equation in LaTeX (polynomial = 0)'
  degree:
    pt: 'o grau do polinômio'
    en: 'the degree of the polynomial'
  gain:
    pt: 'o nome do ganho (K)'
    en: 'the name of the gain (K)'
  has_sensor:
    pt: 'verdadeiro quando há H(s)'
    en: 'true when there is an H(s)'
words:
  root:
    pt: '{{n}} raiz'
    en: '{{n}} root'
  roots:
    pt: '{{n}} raízes'
    en: '{{n}} roots'
verdicts:
  stable:
    pt: 'estável'
    en: 'stable'
  marginal:
    pt: 'marginalmente estável'
    en: 'marginally stable'
  unstable:
    pt: 'instável'
    en: 'unstable'
verdict_options:
  stable:
    pt: 'estável'
    en: 'stable'
  marginal:
    pt: 'marginalmente estável'
    en: 'marginally stable'
  unstable:
    pt: 'instável'
    en: 'unstable'
case_options:
  none:
    pt: 'nenhum'
    en: 'none'
  I:
    pt: 'caso especial I (zero na primeira coluna)'
    en: 'special case I (a zero in the first column)'
  II:
    pt: 'caso especial II (linha de zeros)'
    en: 'special case II (a row of zeros)'
ask:
  char_poly:
    prompt:
      pt: 'Escreva o polinômio característico da malha fechada, ${{equation}} = 0$, em potências de $s$.'
      en: 'Write the closed-loop characteristic polynomial, ${{equation}} = 0$, in powers of $s$.'
    mistakes:
      positive-feedback:
        pt: 'A realimentação é negativa: a equação característica é 1 + K·G(s)·H(s) = 0, não 1 − K·G(s)·H(s) = 0.'
        en: 'The feedback is negative: the characteristic equation is 1 + K·G(s)·H(s) = 0, not 1 − K·G(s)·H(s) = 0.'
  range:
    prompt:
      pt: 'Para que valores de $K$ a malha fechada é estável? (Responda com um intervalo, uma desigualdade ou uma união.)'
      en: 'For which values of $K$ is the closed loop stable? (Answer with an interval, an inequality or a union.)'
    mistakes:
      degree-drop:
        pt: 'Onde o coeficiente dominante se anula o grau do polinômio cai: decida esse valor de K à parte (as raízes do polinômio de grau menor); aqui ele pertence ao conjunto.'
        en: 'Where the leading coefficient vanishes the degree of the polynomial drops: decide that value of K on its own (the roots of the lower-degree polynomial); here it belongs to the set.'
      isolated-point:
        pt: 'Há um valor isolado de K em que uma entrada da primeira coluna se anula (raízes sobre o eixo imaginário): ele deve ser excluído.'
        en: 'At an isolated value of K an entry of the first column vanishes (roots on the imaginary axis): it must be excluded.'
      positive-coefficients:
        pt: 'Coeficientes todos positivos é condição necessária, mas não suficiente: é preciso que toda a primeira coluna da tabela de Routh seja positiva.'
        en: 'All coefficients positive is a necessary condition, not a sufficient one: every entry of the Routh first column must be positive.'
      one-row-only:
        pt: 'Você usou só a condição da linha {{row}} da primeira coluna; todas as entradas da primeira coluna devem ser positivas ao mesmo tempo.'
        en: 'You used only the condition of row {{row}} of the first column; every entry of the first column must be positive at the same time.'
  critical_gain:
    prompt:
      pt: 'Qual é o ganho crítico $K^*$, no qual raízes da malha fechada ficam sobre o eixo imaginário?'
      en: 'What is the critical gain $K^*$, at which closed-loop roots lie on the imaginary axis?'
  omega:
    prompt:
      pt: 'Com que frequência (em rad/s) a malha fechada oscila no ganho crítico?'
      en: 'At which frequency (in rad/s) does the closed loop oscillate at the critical gain?'
    mistakes:
      omega-squared:
        pt: 'Esse é ω², a raiz de A(s) em s²; a frequência é ω = √(ω²).'
        en: 'That is ω², the root of A(s) in s²; the frequency is ω = √(ω²).'
      hertz:
        pt: 'A frequência pedida é em rad/s (ω), não em Hz (ω/2π).'
        en: 'The frequency asked for is in rad/s (ω), not in Hz (ω/2π).'
  table_in_K:
    prompt:
      pt: 'Complete a tabela de Routh em função de $K$ (uma linha por potência de $s$, da mais alta à mais baixa; linhas separadas por ponto e vírgula ou por quebras de linha, entradas por vírgulas).'
      en: 'Complete the Routh table as a function of $K$ (one row per power of $s$, highest first; rows separated by semicolons or line breaks, entries by commas).'
  rhp:
    prompt:
      pt: 'Quantas raízes têm parte real positiva (semiplano direito)?'
      en: 'How many roots have a positive real part (right half plane)?'
    mistakes:
      axis-as-rhp:
        pt: 'As raízes sobre o eixo imaginário (do polinômio auxiliar) não estão no semiplano direito: não as conte ali.'
        en: 'The roots on the imaginary axis (from the auxiliary polynomial) are not in the right half plane: do not count them there.'
      epsilon-sign-ignored:
        pt: 'Ao tomar ε → 0⁺, os termos em 1/ε dominam e podem trocar o sinal da entrada (ex.: −3 − 2/ε < 0); não os despreze.'
        en: 'As ε → 0⁺ the 1/ε terms dominate and may change the sign of the entry (e.g. −3 − 2/ε < 0); do not drop them.'
      epsilon-row-ignored:
        pt: 'A linha com ε também conta: tome ε → 0⁺ e conte as trocas de sinal que passam por ela.'
        en: 'The row with ε counts too: take ε → 0⁺ and count the sign changes through it.'
  jw:
    prompt:
      pt: 'Quantas raízes estão sobre o eixo imaginário (contando $s = 0$ e multiplicidades)?'
      en: 'How many roots lie on the imaginary axis (counting $s = 0$ and multiplicities)?'
    mistakes:
      zero-means-axis:
        pt: 'Um zero só no primeiro elemento (caso especial I) não indica raízes no eixo imaginário: troque-o por ε e conte as trocas de sinal.'
        en: 'A zero first element alone (special case I) does not mean roots on the imaginary axis: replace it by ε and count the sign changes.'
      zero-row-ignored:
        pt: 'A linha de zeros (caso especial II) indica raízes simétricas em relação à origem: as do polinômio auxiliar sobre o eixo imaginário contam aqui.'
        en: 'The row of zeros (special case II) means roots symmetric about the origin: those of the auxiliary polynomial on the imaginary axis count here.'
  lhp:
    prompt:
      pt: 'Quantas raízes têm parte real negativa (semiplano esquerdo)?'
      en: 'How many roots have a negative real part (left half plane)?'
    mistakes:
      axis-as-lhp:
        pt: 'As raízes sobre o eixo imaginário não estão no semiplano esquerdo aberto.'
        en: 'The roots on the imaginary axis are not in the open left half plane.'
  verdict:
    prompt:
      pt: 'O sistema é estável, marginalmente estável ou instável?'
      en: 'Is the system stable, marginally stable or unstable?'
    mistakes:
      zero-row-stable:
        pt: 'A linha de zeros indica raízes sobre o eixo imaginário (polinômio auxiliar): o sistema é marginalmente estável, não estável.'
        en: 'The row of zeros means roots on the imaginary axis (auxiliary polynomial): the system is marginally stable, not stable.'
      positive-coefficients:
        pt: 'Coeficientes todos positivos não bastam: há trocas de sinal na primeira coluna (raízes no semiplano direito).'
        en: 'All coefficients positive is not enough: the first column changes sign (roots in the right half plane).'
      repeated-axis-roots:
        pt: 'Há raízes repetidas sobre o eixo imaginário: a resposta cresce (t·sen ωt), o sistema é instável.'
        en: 'There are repeated roots on the imaginary axis: the response grows (t·sin ωt), the system is unstable.'
      rhp-ignored:
        pt: 'Além das raízes sobre o eixo, há raízes no semiplano direito (trocas de sinal na primeira coluna): instável.'
        en: 'Besides the roots on the axis there are roots in the right half plane (sign changes in the first column): unstable.'
  special_case:
    prompt:
      pt: 'Qual caso especial ocorre na tabela de Routh: nenhum, I (zero na primeira coluna) ou II (linha de zeros)?'
      en: 'Which special case occurs in the Routh table: none, I (a zero in the first column) or II (a row of zeros)?'
    solutions:
      none:
        pt: 'Nenhum: a tabela é regular.'
        en: 'No special case: the table is regular.'
      I:
        pt: 'Caso especial I: um zero na primeira coluna, trocado por $\varepsilon$.'
        en: 'Special case I: a zero in the first column, replaced by $\varepsilon$.'
      II:
        pt: 'Caso especial II: uma linha de zeros, trocada pela derivada do polinômio auxiliar.'
        en: 'Special case II: a row of zeros, replaced by the derivative of the auxiliary polynomial.'
    mistakes:
      zero-row-as-epsilon:
        pt: 'Toda a linha é nula (mesmo uma linha de um só elemento): é o caso especial II, resolvido com o polinômio auxiliar, não com ε.'
        en: 'The whole row is zero (even a one-element row): that is special case II, handled with the auxiliary polynomial, not with ε.'
      zero-element-as-zero-row:
        pt: 'Só o primeiro elemento da linha é nulo, não a linha inteira: é o caso especial I (troque-o por ε).'
        en: 'Only the first element of the row is zero, not the whole row: that is special case I (replace it by ε).'
  table:
    prompt:
      pt: 'Complete a tabela de Routh (uma linha por potência de $s$, da mais alta à mais baixa, linhas separadas por ponto e vírgula ou quebras de linha, entradas por vírgulas; escreva $\varepsilon$ como eps e, para uma linha de zeros, a linha que a substitui).'
      en: 'Complete the Routh table (one row per power of $s$, highest first, rows separated by semicolons or line breaks, entries by commas; write $\varepsilon$ as eps and, for a row of zeros, the row that replaces it).'
    prompt_signs:
      pt: 'Complete a tabela de Routh (uma linha por potência de $s$, da mais alta à mais baixa, linhas separadas por ponto e vírgula ou quebras de linha, entradas por vírgulas; escreva $\varepsilon$ como eps e, para uma linha de zeros, a linha que a substitui; basta a primeira coluna).'
      en: 'Complete the Routh table (one row per power of $s$, highest first, rows separated by semicolons or line breaks, entries by commas; write $\varepsilon$ as eps and, for a row of zeros, the row that replaces it; the first column is enough).'
    mistakes:
      zero-row-as-epsilon:
        pt: 'A linha s^1 é inteira nula (caso especial II): use a derivada do polinômio auxiliar da linha acima, não ε.'
        en: 'Row s^1 is entirely zero (special case II): use the derivative of the auxiliary polynomial of the row above, not ε.'
explain:
  equation:
    title:
      pt: 'Equação característica'
      en: 'Characteristic equation'
  necessary:
    title:
      pt: 'Condição necessária'
      en: 'Necessary condition'
    body:
      pt: 'Todos os coeficientes positivos: ${{condition}}$. É necessária, mas não suficiente: a tabela de Routh decide.'
      en: 'All coefficients positive: ${{condition}}$. Necessary, not sufficient: the Routh table decides.'
  table_in_K:
    title:
      pt: 'Tabela de Routh'
      en: 'Routh table'
    body:
      pt: 'Os coeficientes formam as duas primeiras linhas; as demais vêm da regra de Routh.'
      en: 'The coefficients fill the first two rows; the others follow from Routh''s rule.'
  conditions:
    title:
      pt: 'Condições da primeira coluna'
      en: 'First-column conditions'
    body:
      pt: 'Primeira coluna: ${{first}}$. Para que não haja troca de sinal, todas devem ser positivas: $$ {{conditions}} $$'
      en: 'First column: ${{first}}$. For no sign change, all must be positive: $$ {{conditions}} $$'
    body_none:
      pt: 'Primeira coluna: ${{first}}$. Para que não haja troca de sinal, todas devem ser positivas: não há condição em $K$.'
      en: 'First column: ${{first}}$. For no sign change, all must be positive: there is no condition on $K$.'
  degree_drop:
    title:
      pt: 'Queda de grau'
      en: 'A degree drop'
    body:
      pt: 'Em $K = {{K}}$ o coeficiente de $s^{{{n}}}$ se anula e o grau cai para {{m}}: $$p(s) = {{poly}}.$$ A tabela em $K$ divide por esse coeficiente e não vale ali; decide-se o ponto à parte. {{verdict}}'
      en: 'At $K = {{K}}$ the coefficient of $s^{{{n}}}$ vanishes and the degree drops to {{m}}: $$p(s) = {{poly}}.$$ The table in $K$ divides by that coefficient and does not hold there; the point is decided on its own. {{verdict}}'
    stable:
      pt: 'Pela tabela de Routh desse polinômio, todas as suas raízes estão no semiplano esquerdo aberto: $K = {{K}}$ pertence ao conjunto.'
      en: 'By the Routh table of that polynomial every root of it is in the open left half plane: $K = {{K}}$ belongs to the set.'
    constant:
      pt: 'Uma constante não nula não tem raízes (nenhuma fora do semiplano esquerdo aberto): $K = {{K}}$ pertence ao conjunto.'
      en: 'A nonzero constant has no roots (none outside the open left half plane): $K = {{K}}$ belongs to the set.'
    unstable:
      pt: 'Nem todas as raízes desse polinômio estão no semiplano esquerdo aberto: $K = {{K}}$ fica fora do conjunto.'
      en: 'Not every root of that polynomial is in the open left half plane: $K = {{K}}$ is not in the set.'
  range:
    title:
      pt: 'Conclusão'
      en: 'Conclusion'
    stable_iff:
      pt: 'A malha fechada é estável se e somente se ${{condition}}$.{{excluded}}'
      en: 'The closed loop is stable if and only if ${{condition}}$.{{excluded}}'
    excluded:
      pt: ' O(s) ponto(s) isolado(s) {{points}} fica(m) de fora: ali há raízes sobre o eixo imaginário.'
      en: ' The isolated point(s) {{points}} are excluded: there the loop has roots on the imaginary axis.'
    never:
      pt: 'Nenhum valor de $K$ torna a malha fechada estável: $K \in \emptyset$.'
      en: 'No value of $K$ makes the closed loop stable: $K \in \emptyset$.'
  critical:
    title:
      pt: 'Ganho crítico e frequência de oscilação'
      en: 'Critical gain and frequency'
    auxiliary:
      pt: 'Em $K^* = {{K}}$ a linha $s^{{{row}}}$ se anula (caso especial II). O polinômio auxiliar da linha $s^{{{arow}}}$ é $$A(s) = {{A}} = 0 \quad\Longrightarrow\quad s = \pm j{{w}},$$ logo a malha oscila com $\omega = {{w}}$ rad/s.'
      en: 'At $K^* = {{K}}$ the row $s^{{{row}}}$ vanishes (special case II). The auxiliary polynomial of row $s^{{{arow}}}$ is $$A(s) = {{A}} = 0 \quad\Longrightarrow\quad s = \pm j{{w}},$$ so the loop oscillates at $\omega = {{w}}$ rad/s.'
    roots:
      pt: 'Em $K^* = {{K}}$ o polinômio tem as raízes $s = \pm j{{w}}$ (parte real e imaginária de $p(j\omega)$ nulas): a malha oscila com $\omega = {{w}}$ rad/s.'
      en: 'At $K^* = {{K}}$ the polynomial has the roots $s = \pm j{{w}}$ (real and imaginary parts of $p(j\omega)$ zero): the loop oscillates at $\omega = {{w}}$ rad/s.'
  picture:
    title:
      pt: 'Verificação gráfica'
      en: 'A picture'
    body:
      pt: 'Para $K = {{K}}$, dentro da faixa, todos os polos estão no semiplano esquerdo.'
      en: 'For $K = {{K}}$, inside the range, every pole is in the left half plane.'
  polynomial:
    title:
      pt: 'Polinômio característico'
      en: 'Characteristic polynomial'
    origin:
      pt: '$${{equation}} = 0$$ O termo independente é nulo: $s = 0$ é raiz de multiplicidade {{k}}; a tabela é montada para $p(s)/s^{{{k}}} = {{reduced}}$.'
      en: '$${{equation}} = 0$$ The constant term is zero: $s = 0$ is a root of multiplicity {{k}}; the table is built for $p(s)/s^{{{k}}} = {{reduced}}$.'
    positive:
      pt: '$${{equation}} = 0$$ Todos os coeficientes são positivos (condição necessária); a tabela de Routh decide.'
      en: '$${{equation}} = 0$$ Every coefficient is positive (the necessary condition); the Routh table decides.'
    not_positive:
      pt: '$${{equation}} = 0$$ Há coeficiente nulo ou negativo: a condição necessária falha, o sistema não é estável; a tabela diz onde estão as raízes.'
      en: '$${{equation}} = 0$$ A coefficient is zero or negative: the necessary condition fails, the system is not stable; the table tells where the roots are.'
  table:
    title:
      pt: 'Tabela de Routh'
      en: 'Routh table'
    regular:
      pt: 'Tabela regular: nenhum caso especial.'
      en: 'A regular table: no special case.'
    case_I:
      pt: 'Na linha $s^{{{power}}}$ o primeiro elemento é zero (o resto não): caso especial I, troca-se o zero por $\varepsilon > 0$ pequeno e os sinais são os limites $\varepsilon \to 0^+$.'
      en: 'In row $s^{{{power}}}$ the first element is zero (the rest is not): special case I, the zero becomes a small $\varepsilon > 0$ and the signs are the limits $\varepsilon \to 0^+$.'
    times_s_plus_a:
      pt: 'Outra saída: multiplicar $p(s)$ por $(s + {{a}})$, que só acrescenta uma raiz no semiplano esquerdo; a tabela de $(s + {{a}})\,p(s)$ é regular, com primeira coluna ${{first}}$ e {{changes}} troca(s) de sinal, o mesmo número de raízes no semiplano direito.'
      en: 'Another way: multiply $p(s)$ by $(s + {{a}})$, which only adds a root in the left half plane; the table of $(s + {{a}})\,p(s)$ is regular, with first column ${{first}}$ and {{changes}} sign change(s), the same number of roots in the right half plane.'
    case_II:
      pt: 'A linha $s^{{{power}}}$ é toda nula{{limit}}: caso especial II. O polinômio auxiliar da linha de cima é $A(s) = {{A}}$; os coeficientes de sua derivada, $A''(s) = {{dA}}$, substituem a linha de zeros. As raízes de $A(s)$ são raízes do polinômio, simétricas em relação à origem: ${{roots}}$.'
      en: 'Row $s^{{{power}}}$ is entirely zero{{limit}}: special case II. The auxiliary polynomial of the row above is $A(s) = {{A}}$; the coefficients of its derivative, $A''(s) = {{dA}}$, replace the row of zeros. The roots of $A(s)$ are roots of the polynomial, symmetric about the origin: ${{roots}}$.'
    in_limit:
      pt: ' (no limite $\varepsilon \to 0$)'
      en: ' (in the limit $\varepsilon \to 0$)'
  first_column:
    title:
      pt: 'Primeira coluna'
      en: 'First column'
    body:
      pt: 'Primeira coluna: ${{first}}$; sinais{{limit}}: {{signs}}. Número de trocas de sinal: {{changes}} = número de raízes no semiplano direito.'
      en: 'First column: ${{first}}$; signs{{limit}}: {{signs}}. Number of sign changes: {{changes}} = number of roots in the right half plane.'
  conclusion:
    title:
      pt: 'Conclusão'
      en: 'Conclusion'
    body:
      pt: '{{rhp}} no semiplano direito, {{jw}} sobre o eixo imaginário e {{lhp}} no semiplano esquerdo: o sistema é **{{verdict}}** ({{why}}).'
      en: '{{rhp}} in the right half plane, {{jw}} on the imaginary axis and {{lhp}} in the left half plane: the system is **{{verdict}}** ({{why}}).'
    why:
      stable:
        pt: 'todas as raízes no semiplano esquerdo aberto'
        en: 'every root in the open left half plane'
      marginal:
        pt: 'raízes simples sobre o eixo imaginário e nenhuma no semiplano direito'
        en: 'simple roots on the imaginary axis and none in the right half plane'
      rhp:
        pt: 'há raízes no semiplano direito'
        en: 'there are roots in the right half plane'
      repeated:
        pt: 'há raízes repetidas sobre o eixo imaginário'
        en: 'there are repeated roots on the imaginary axis'
figures:
  pz:
    pt: 'Polos (×) e zeros (○) da malha fechada para $K = {{K}}$ (estável).'
    en: 'Closed-loop poles (×) and zeros (○) for $K = {{K}}$ (stable).'
  pz_critical:
    pt: 'Polos (×) e zeros (○) no ganho crítico $K^* = {{K}}$: um par em $\pm j{{w}}$.'
    en: 'Poles (×) and zeros (○) at the critical gain $K^* = {{K}}$: a pair at $\pm j{{w}}$.'
  roots:
    pt: 'Raízes de ${{poly}}$ no plano $s$: {{rhp}} no semiplano direito, {{jw}} sobre o eixo imaginário, {{lhp}} no semiplano esquerdo.'
    en: 'Roots of ${{poly}}$ in the $s$-plane: {{rhp}} in the right half plane, {{jw}} on the imaginary axis, {{lhp}} in the left half plane.'
