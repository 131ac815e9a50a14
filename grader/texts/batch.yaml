# Texts of `grader grade`'s reports (grader/batch/reports.py): feedback-* for the feedback
# files and grades.csv's issues, summary-* for summary.md.
feedback-heading:
  en: Feedback
  pt: Devolutiva
feedback-set:
  en: Set
  pt: Lista
feedback-total:
  en: Total
  pt: Total
feedback-answer:
  en: Answer (as typed)
  pt: Resposta (como digitada)
feedback-answer-cut:
  en: '(cut: the first {shown} of its {total} characters are shown)'
  pt: '(cortada: mostrados os primeiros {shown} de seus {total} caracteres)'
feedback-understood:
  en: Understood
  pt: Entendido
feedback-verdict:
  en: Verdict
  pt: Resultado
feedback-comment:
  en: Feedback
  pt: Comentário
feedback-points:
  en: Points
  pt: Pontos
feedback-right:
  en: correct
  pt: correto
feedback-partial:
  en: partial credit
  pt: crédito parcial
feedback-wrong:
  en: not correct
  pt: incorreto
feedback-unparsable:
  en: could not read the answer
  pt: não foi possível ler a resposta
feedback-timeout:
  en: could not grade (time limit) — try a simpler form
  pt: não foi possível corrigir (tempo esgotado) — tente uma forma mais simples
feedback-worker-error:
  en: could not grade — try a simpler form
  pt: não foi possível corrigir — tente uma forma mais simples
feedback-error:
  en: could not grade (internal error)
  pt: não foi possível corrigir (erro interno)
feedback-missing:
  en: no answer
  pt: sem resposta
feedback-no-key:
  en: not in your answer key
  pt: não está no seu gabarito
feedback-unknown:
  en: 'You are not in the answer key: nothing was graded. Ask your instructor.'
  pt: 'Você não está no gabarito: nada foi corrigido. Fale com o professor.'
feedback-could-not-grade:
  en: could not grade
  pt: não foi possível corrigir
summary-title:
  en: Summary
  pt: Resumo
summary-file:
  en: Responses
  pt: Respostas
summary-questions:
  en: Questions
  pt: Questões
summary-question:
  en: question
  pt: questão
summary-points:
  en: points
  pt: pontos
summary-mean:
  en: mean score
  pt: nota média
summary-right:
  en: right
  pt: certas
summary-partial:
  en: partial
  pt: parciais
summary-wrong:
  en: wrong
  pt: erradas
summary-unparsable:
  en: unparsable
  pt: ilegíveis
summary-timeout:
  en: could not grade
  pt: não corrigidas
summary-missing:
  en: missing
  pt: em branco
summary-notes:
  en: Notes
  pt: Notas
summary-mistakes:
  en: Known mistakes
  pt: Erros conhecidos
summary-note:
  en: note
  pt: nota
summary-count:
  en: count
  pt: vezes
summary-share:
  en: share
  pt: fração
summary-reported:
  en: Reported rows
  pt: Linhas relatadas
summary-line:
  en: line
  pt: linha
summary-status:
  en: status
  pt: situação
summary-student:
  en: student
  pt: aluno
summary-detail:
  en: detail
  pt: detalhe
summary-contents:
  en: contents
  pt: conteúdo
summary-none:
  en: None.
  pt: Nenhuma.
summary-mean-def:
  en: 'Mean score: over the students who have the question in their key, a missing answer counting 0 and an answer that could not be graded left out; 1 = full marks.'
  pt: 'Nota média: entre os alunos que têm a questão no gabarito, resposta em branco conta 0 e resposta não corrigida fica de fora; 1 = nota máxima.'
summary-students:
  en: students in the key
  pt: alunos no gabarito
summary-unknown:
  en: unknown students
  pt: alunos desconhecidos
summary-graded:
  en: answers graded
  pt: respostas corrigidas
summary-records:
  en: records
  pt: registros
summary-lang:
  en: language
  pt: idioma
summary-failures:
  en: Answers that could not be graded (not timeouts)
  pt: Respostas que não puderam ser corrigidas (sem ser por tempo)
