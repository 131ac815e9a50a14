# Texts of grader.notebook: what an nbgrader test cell and a self-check print.
no-answer:
  en: 'No answer: `{name}` is not defined (write your answer in the cell above and run it).'
  pt: 'Sem resposta: `{name}` não está definida (escreva sua resposta na célula acima e execute-a).'
no-credit:
  en: No credit for this question.
  pt: Sem pontos nesta questão.
could-not-grade:
  en: This answer could not be graded in time; it was NOT judged wrong. Your instructor will review it.
  pt: Não foi possível corrigir esta resposta a tempo; ela NÃO foi considerada errada. Seu professor vai
    revisá-la.
points:
  en: 'Points: {got} of {total}.'
  pt: 'Pontos: {got} de {total}.'
check-right:
  en: ✔ {feedback}
  pt: ✔ {feedback}
check-wrong:
  en: ✘ {feedback}
  pt: ✘ {feedback}
check-partial:
  en: (this answer would get {percent}% of the points)
  pt: (esta resposta valeria {percent}% dos pontos)
id-mismatch:
  en: 'Note: you typed the student id ''{typed}'', but this notebook is graded as ''{actual}'': the questions
    and answers are those of ''{actual}''.'
  pt: 'Atenção: você digitou a identificação ''{typed}'', mas este notebook é corrigido como ''{actual}'':
    as questões e respostas são as de ''{actual}''.'
no-id:
  en: 'No student id: type yours in the cell above (STUDENT_ID = "...") and run it, or set the environment
    variable {envs}.'
  pt: 'Sem identificação do aluno: digite a sua na célula acima (STUDENT_ID = "...") e execute-a, ou defina
    a variável de ambiente {envs}.'
bad-autograde-path:
  en: nbgrader is grading, but the notebook is not in <autograded>/<student>/{assignment}/ (it is in {path}).
  pt: o nbgrader está corrigindo, mas o notebook não está em <autograded>/<aluno>/{assignment}/ (está
    em {path}).
saved:
  en: 'Answers written to {path}: hand in that file.'
  pt: 'Respostas gravadas em {path}: entregue esse arquivo.'
