# Texts of the tf answer type: `example` (the comment of a notebook answer cell)
# and the feedback of its notes.
example:
  en: '"(s + 1)/(s^2 + 2s + 5)"'
  pt: '"(s + 1)/(s^2 + 2s + 5)"'
cancelled-pole-zero:
  en: 'Correct. Note: your form has a pole-zero pair that cancels ({factor}).'
  pt: 'Correto. Observação: a sua forma tem um par polo-zero que se cancela ({factor}).'
cancelled-pole-zero-forbidden:
  en: 'Not correct as a system: your form has a pole-zero cancellation ({factor}) that the system does
    not have.'
  pt: 'Incorreto como sistema: a sua forma tem um cancelamento polo-zero ({factor}) que o sistema não
    tem.'
missing-pole-zero:
  en: Equal after cancellation, but the system keeps a pole-zero pair that your form cancelled; do not
    cancel it.
  pt: Igual depois de cancelar, mas o sistema mantém um par polo-zero que a sua forma cancelou; não o
    cancele.
not-rational:
  en: 'Not correct: a rational function of {var} was expected.'
  pt: 'Incorreto: era esperada uma função racional de {var}.'
# how the answer is asked in a Moodle Cloze question
moodle-hint:
  en: '(numerator and denominator with no common factor, the denominator normalized so that the coefficient of its highest power of {var} is 1; each coefficient a decimal number with {digits} significant figures)'
  pt: '(numerador e denominador sem fator comum, o denominador normalizado para que o coeficiente da sua maior potência de {var} seja 1; cada coeficiente um número decimal com {digits} algarismos significativos)'
