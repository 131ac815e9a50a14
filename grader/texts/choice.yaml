# Texts of the choice answer type: `example` (the comment of a notebook answer cell)
# and the feedback of its notes.
example:
  en: '"{options}"'
  pt: '"{options}"'
choice-unknown:
  en: 'answer with one of the options: {options}.'
  pt: 'responda com uma das opções: {options}.'
choice-ambiguous:
  en: 'the answer names more than one option, or none for sure: give one of the options: {options}.'
  pt: 'a resposta indica mais de uma opção, ou nenhuma com certeza: dê uma das opções: {options}.'
