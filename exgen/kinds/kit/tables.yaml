# Texts of exgen/kinds/kit/tables.py (see exgen/kinds/kit/text.py)
notes:
  epsilon:
    pt: 'primeiro elemento nulo substituído por $\varepsilon \to 0^+$ (caso especial I)'
    en: 'zero first element replaced by $\varepsilon \to 0^+$ (special case I)'
  auxiliary:
    pt: "linha de zeros: coeficientes de $A'(s) = {{dA}}$, com $A(s) = {{A}}$ (caso especial II)"
    en: "row of zeros: coefficients of $A'(s) = {{dA}}$, with $A(s) = {{A}}$ (special case II)"
  zero_row:
    pt: 'linha de zeros (caso especial II)'
    en: 'row of zeros (special case II)'
to_complete:
  pt: 'Tabela de Routh a completar'
  en: 'Routh table to complete'
