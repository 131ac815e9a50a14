# Texts every answer type shares: the frame of a verdict, and notes several types give.
understood:
  en: 'Understood: {value}'
  pt: 'Entendi: {value}'
correct:
  en: Correct.
  pt: Correto.
correct-exact:
  en: 'Correct. Exact value: {exact}.'
  pt: 'Correto. Valor exato: {exact}.'
approximate:
  en: 'Correct (within the tolerance). Exact value: {exact}.'
  pt: 'Correto (dentro da tolerância). Valor exato: {exact}.'
wrong:
  en: Not correct.
  pt: Incorreto.
unparsable:
  en: 'Could not read the answer: {detail}'
  pt: 'Não foi possível ler a resposta: {detail}'
timeout:
  en: Could not grade — try a simpler form.
  pt: Não foi possível corrigir — tente uma forma mais simples.
worker-error:
  en: Could not grade — try a simpler form.
  pt: Não foi possível corrigir — tente uma forma mais simples.
mistake:
  en: 'Not correct: this is a known mistake.'
  pt: 'Incorreto: este é um erro conhecido.'
not-exact:
  en: Close, but an exact value is asked for (a fraction, a root…), not a decimal approximation.
  pt: Perto, mas é pedido o valor exato (uma fração, uma raiz…), não uma aproximação decimal.
not-number:
  en: a number was expected.
  pt: era esperado um número.
wrong-sign:
  en: 'Not correct: the sign is wrong.'
  pt: 'Incorreto: o sinal está errado.'
constant-factor:
  en: 'Not correct: off by a constant factor.'
  pt: 'Incorreto: difere por um fator constante.'
'yes':
  en: 'yes'
  pt: sim
'no':
  en: 'no'
  pt: não
too-long:
  en: the answer is too long.
  pt: a resposta é longa demais.
empty:
  en: the answer is empty.
  pt: a resposta está vazia.
internal-error:
  en: "Could not grade this answer: the grader met an internal error. It is not counted as wrong; please tell your instructor."
  pt: "Não foi possível corrigir esta resposta: o corretor encontrou um erro interno. Ela não conta como errada; avise o professor."
ignored:
  en: "(ignored: “{text}”)"
  pt: "(ignorado: “{text}”)"
# rounding and units (issue 11)
too-few-digits:
  en: 'Close, but give {digits} significant figures.'
  pt: 'Perto, mas dê {digits} algarismos significativos.'
wrong-unit:
  en: 'Not correct: {unit} is not a unit of this quantity (the question asks for {asked}).'
  pt: 'Incorreto: {unit} não é uma unidade desta grandeza (a questão pede {asked}).'
percent-sign:
  en: 'Write the percentage with its % sign, or the fraction itself.'
  pt: 'Escreva a porcentagem com o sinal %, ou a própria fração.'
precision-hint:
  en: '(give {digits} significant figures)'
  pt: '(dê {digits} algarismos significativos)'
moodle-decimal-hint:
  en: '(a decimal number such as 0.125, not a fraction; {digits} significant figures)'
  pt: '(um número decimal, como 0,125, não uma fração; {digits} algarismos significativos)'
moodle-integer-hint:
  en: '(an integer)'
  pt: '(um número inteiro)'
moodle-regrade-hint:
  en: '(type it as the grader reads it, e.g. (2*K + 1)/(s^2 + 3*s); Moodle only compares the text: the grade of this field comes from the regrade with grader grade)'
  pt: '(digite como o grader lê, p. ex. (2*K + 1)/(s^2 + 3*s); o Moodle só compara o texto: a nota deste campo vem da recorreção com grader grade)'
decimal-comma:
  en: 'in English the decimal separator is a point, not a comma (or answer in Portuguese).'
  pt: 'em inglês o separador decimal é o ponto, não a vírgula (ou responda em português).'
decimal-comma-read:
  en: 'Not correct as read: in English a comma separates thousands ({typed} is {read}); the decimal separator is a point.'
  pt: 'Incorreto como lido: em inglês a vírgula separa milhares ({typed} é {read}); o separador decimal é o ponto.'
