# The words of exgen's nbgrader notebooks and of `exgen nbgrader autograde`, per language.
pt:
  student: Aluno
  from:
    autograde: pasta do nbgrader
    typed: digitada
    EXGEN_STUDENT_ID: EXGEN_STUDENT_ID
    JUPYTERHUB_USER: usuário do JupyterHub
  variant: variante
  id_format: 'Atenção: a identificação `{id}` não tem o formato das identificações desta turma (por exemplo
    `{example}`). Confira-a antes de continuar: as suas questões dependem dela.'
  answer_in: resposta em
  unknown_question: 'questão desconhecida: {qid}'
  no_data: 'arquivo {name} não encontrado ao lado deste notebook: abra o notebook na pasta da tarefa'
  computed: 'Não foi possível corrigir: escreva o valor (um número, ou um texto entre aspas), não um código
    que o calcula. O professor vai corrigir esta resposta.'
  unreadable: 'Não foi possível ler esta resposta no notebook (escreva `{name} = valor` numa linha). O professor
    vai corrigir esta resposta.'
  static: 'Corrigido a partir do texto do notebook enviado.'
  kernel_stopped: 'O notebook interrompeu o próprio kernel durante a correção; as notas são as das respostas
    escritas nele.'
  graded_outside: 'a nota vem de `exgen nbgrader autograde`'
en:
  student: Student
  from:
    autograde: nbgrader folder
    typed: typed
    EXGEN_STUDENT_ID: EXGEN_STUDENT_ID
    JUPYTERHUB_USER: JupyterHub user
  variant: variant
  id_format: 'Note: the id `{id}` does not have the format of this course''s ids (for example `{example}`).
    Check it before you go on: your questions depend on it.'
  answer_in: answer in
  unknown_question: 'unknown question: {qid}'
  no_data: '{name} not found beside this notebook: open the notebook in the assignment''s folder'
  computed: 'Could not grade: write the value (a number, or text in quotes), not code that computes it. Your
    instructor will grade this answer.'
  unreadable: 'Could not read this answer from the notebook (write `{name} = value` on a line of its own).
    Your instructor will grade this answer.'
  static: 'Graded from the text of the submitted notebook.'
  kernel_stopped: 'The notebook stopped its own kernel while it was graded; the grades are those of the answers
    written in it.'
  graded_outside: 'graded by `exgen nbgrader autograde`'
