# The words of the notebook runtime, per language (read once, on first use).
pt:
  student: Aluno
  from:
    autograde: pasta do nbgrader
    typed: digitada
    EXGEN_STUDENT_ID: EXGEN_STUDENT_ID
    JUPYTERHUB_USER: usuário do JupyterHub
  answer_in: resposta em
  points: pontos
  point: ponto
  unknown_question: 'questão desconhecida: {qid} (questões: {known})'
  no_data: 'arquivo {name} não encontrado em {folder}: abra o notebook na pasta da tarefa'
en:
  student: Student
  from:
    autograde: nbgrader folder
    typed: typed
    EXGEN_STUDENT_ID: EXGEN_STUDENT_ID
    JUPYTERHUB_USER: JupyterHub user
  answer_in: answer in
  points: points
  point: point
  unknown_question: 'unknown question: {qid} (questions: {known})'
  no_data: '{name} not found in {folder}: open the notebook in the assignment''s folder'
