# The words of `exgen serve`'s pages, one template per language.
app-title: {en: Self-check, pt: Autoverificação}
login-title: {en: Log in to check your answers, pt: Entre para conferir suas respostas}
student-id: {en: Student id, pt: Identificação do(a) aluno(a)}
access-code: {en: Access code (printed on your sheet), pt: Código de acesso (impresso na sua lista)}
language: {en: Language, pt: Idioma}
log-in: {en: Log in, pt: Entrar}
log-out: {en: Log out, pt: Sair}
wrong-code: {en: 'Wrong student id or access code.', pt: 'Identificação ou código de acesso incorretos.'}
session-expired: {en: 'Your session is no longer valid: log in again.', pt: 'Sua sessão não é mais válida: entre de novo.'}
log-in-first: {en: 'Log in first.', pt: 'Entre primeiro.'}
not-yours: {en: 'This page is not yours: you can open only your own sheet.', pt: 'Esta página não é sua: você só pode abrir a sua própria lista.'}
no-question: {en: 'No such question on your sheet.', pt: 'Não há essa questão na sua lista.'}
no-figure: {en: 'No such figure on your sheet.', pt: 'Não há essa figura na sua lista.'}
csrf: {en: 'The form has expired or did not come from this page (CSRF token missing or wrong): reload the page and try again.', pt: 'O formulário expirou ou não veio desta página (token CSRF ausente ou errado): recarregue a página e tente de novo.'}
too-large: {en: 'The request is too large (at most {limit} KiB).', pt: 'A requisição é grande demais (no máximo {limit} KiB).'}
answer-too-long: {en: 'The answer is too long (at most {limit} characters).', pt: 'A resposta é longa demais (no máximo {limit} caracteres).'}
bad-form: {en: 'The request could not be read.', pt: 'Não foi possível ler a requisição.'}
slow-down: {en: 'Too many checks in a short time: wait a minute and try again.', pt: 'Muitas conferências em pouco tempo: espere um minuto e tente de novo.'}
no-attempts-left: {en: 'No attempts left for this question (at most {cap}).', pt: 'Não há mais tentativas para esta questão (no máximo {cap}).'}
closed: {en: 'The deadline has passed: answers are no longer checked.', pt: 'O prazo terminou: as respostas não são mais conferidas.'}
solutions-later: {en: 'The worked solutions appear after the deadline.', pt: 'As resoluções aparecem depois do prazo.'}
not-found: {en: 'Page not found.', pt: 'Página não encontrada.'}
not-allowed: {en: 'This page does not accept that request.', pt: 'Esta página não aceita essa requisição.'}
internal: {en: 'Something went wrong on the server; your last check was not recorded if you saw no verdict.', pt: 'Algo deu errado no servidor; sua última conferência não foi registrada se você não viu o resultado.'}
instructor-only: {en: 'For the instructor only: log in with the token.', pt: 'Só para o(a) professor(a): entre com o token.'}
wrong-token: {en: 'Wrong token.', pt: 'Token incorreto.'}
your-answer: {en: Your answer, pt: Sua resposta}
preview: {en: Preview, pt: Pré-visualizar}
check: {en: Check, pt: Conferir}
attempts: {en: Attempts, pt: Tentativas}
attempts-used: {en: '{used} of {cap} attempts used', pt: '{used} de {cap} tentativas usadas'}
deadline: {en: 'Deadline: {when}', pt: 'Prazo: {when}'}
solutions: {en: Worked solutions, pt: Resoluções}
back: {en: Back to the sheet, pt: Voltar à lista}
right: {en: Correct., pt: Correto.}
right-approximate: {en: Correct (within the tolerance)., pt: Correto (dentro da tolerância).}
preview-timeout: {en: 'Could not read the answer in time — try a simpler form.', pt: 'Não foi possível ler a resposta a tempo — tente uma forma mais simples.'}
outcome-right: {en: right, pt: certa}
outcome-partial: {en: partial, pt: parcial}
outcome-wrong: {en: wrong, pt: errada}
outcome-could-not-grade: {en: could not grade, pt: não corrigida}
outcome-unreadable: {en: not read (no attempt used), pt: não lida (não conta como tentativa)}
instructor: {en: Instructor, pt: Professor(a)}
token: {en: Token, pt: Token}
per-question: {en: Per question, pt: Por questão}
question: {en: Question, pt: Questão}
students-tried: {en: students, pt: alunos}
frequent-notes: {en: Most frequent notes of the answers that were not right, pt: Anotações mais frequentes das respostas que não estavam certas}
settings: {en: Settings, pt: Configurações}
deadline-utc: {en: 'Deadline (UTC; empty: none)', pt: 'Prazo (UTC; vazio: nenhum)'}
max-attempts: {en: 'Attempts per question (0: no cap)', pt: 'Tentativas por questão (0: sem limite)'}
cap: {en: 'Cap', pt: 'Limite'}
show-solutions: {en: Show the worked solutions after the deadline, pt: Mostrar as resoluções depois do prazo}
save: {en: Save, pt: Salvar}
download-grades: {en: Download grades (grades.csv of grader grade), pt: Baixar as notas (grades.csv do grader grade)}
bad-deadline: {en: 'The deadline must read YYYY-MM-DDTHH:MM.', pt: 'O prazo deve ser escrito AAAA-MM-DDTHH:MM.'}
bad-cap: {en: 'An attempt cap must be a whole number from 0 to 1000.', pt: 'Um limite de tentativas deve ser um número inteiro de 0 a 1000.'}
students: {en: '{count} students', pt: '{count} alunos'}
too-many-logins: {en: 'Too many login attempts from this address: wait a minute and try again.', pt: 'Muitas tentativas de entrada deste endereço: espere um minuto e tente de novo.'}
