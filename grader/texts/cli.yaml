# Texts of `grader check`: its report for a person.
cli-result-correct:
  en: 'Result: correct (score {score})'
  pt: 'Resultado: correto (nota {score})'
cli-result-wrong:
  en: 'Result: not correct (score {score})'
  pt: 'Resultado: incorreto (nota {score})'
cli-result-ungraded:
  en: 'Result: not graded'
  pt: 'Resultado: não corrigido'
cli-note:
  en: 'Note: {note}'
  pt: 'Nota técnica: {note}'
