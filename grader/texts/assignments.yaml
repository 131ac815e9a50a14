# Texts of the assignments answer type: `example` (the comment of a notebook answer cell)
# and the feedback of its notes.
example:
  en: '"K_P = 9, K_D = 2"'
  pt: '"K_P = 9; K_D = 2"'
assign-right:
  en: 'Right: {names}.'
  pt: 'Certo: {names}.'
assign-wrong:
  en: 'Wrong: {names}.'
  pt: 'Errado: {names}.'
assign-missing:
  en: 'Missing: {names}.'
  pt: 'Faltando: {names}.'
assign-extra:
  en: 'Not asked for: {names}.'
  pt: 'Não pedido: {names}.'
