# Texts of the set answer type: `example` (the comment of a notebook answer cell)
# and the feedback of its notes.
example:
  en: '"(0, 2) U (3, oo)"'
  pt: '"]0; 2[ U ]3; +∞["'
endpoint-closed:
  en: 'Almost: the bounds are right, but {value} must not be included (open endpoint).'
  pt: 'Quase: os limites estão certos, mas {value} não deve ser incluído (extremo aberto).'
endpoint-open:
  en: 'Almost: the bounds are right, but {value} must be included (closed endpoint).'
  pt: 'Quase: os limites estão certos, mas {value} deve ser incluído (extremo fechado).'
missing-lower-bound:
  en: The upper bound is right, but a lower bound is missing.
  pt: O limite superior está certo, mas falta um limite inferior.
missing-upper-bound:
  en: The lower bound is right, but an upper bound is missing.
  pt: O limite inferior está certo, mas falta um limite superior.
missing-lower-bound-only:
  en: 'Not correct: a lower bound is missing.'
  pt: 'Incorreto: falta um limite inferior.'
missing-upper-bound-only:
  en: 'Not correct: an upper bound is missing.'
  pt: 'Incorreto: falta um limite superior.'
extra-bound:
  en: 'Not correct: the set has a bound at {value} where it should go on without bound.'
  pt: 'Incorreto: o conjunto tem um limite em {value} onde deveria ser ilimitado.'
wrong-endpoint:
  en: The {side} bound is right, but the {other} bound is wrong.
  pt: O limite {side} está certo, mas o limite {other} está errado.
missing-excluded-point:
  en: 'Almost: a point where the condition fails must be excluded from the set.'
  pt: 'Quase: é preciso excluir do conjunto um ponto em que a condição falha.'
union-missing-part:
  en: Each interval given is right, but part of the set is missing.
  pt: Cada intervalo dado está certo, mas falta uma parte do conjunto.
extra-excluded-point:
  en: 'Not correct: the set leaves out a point it should include.'
  pt: 'Incorreto: o conjunto deixa de fora um ponto que deveria incluir.'
extra-part:
  en: 'Not correct: the set has a part it should not have.'
  pt: 'Incorreto: o conjunto tem uma parte que não deveria ter.'
not-a-range:
  en: 'Not correct: that is a single value; the answer is a set of values (an interval, or a union of
    intervals).'
  pt: 'Incorreto: isso é um só valor; a resposta é um conjunto de valores (um intervalo, ou uma união
    de intervalos).'
# the sides named by wrong-endpoint
side-lower:
  en: lower
  pt: inferior
side-upper:
  en: upper
  pt: superior
# a range asked in Moodle as its intervals: brackets (choices) and bounds (fields)
open:
  en: open
  pt: aberto
closed:
  en: closed
  pt: fechado
moodle-hint:
  en: '(for each interval pick whether each end is open or closed, and type its bounds: a decimal number with {digits} significant figures, or oo or ∞ for an infinite one, -oo or -∞ below)'
  pt: '(em cada intervalo escolha se cada extremo é aberto ou fechado, e digite os extremos: um número decimal com {digits} algarismos significativos, ou oo ou ∞ para um infinito, -oo ou -∞ abaixo)'
endpoint-not-real:
  en: "an end of the interval is not a finite real number"
  pt: "um extremo do intervalo não é um número real finito"
