# The messages of grader.parse's errors (ParseError.message_in): str.format templates.
# The note of each message (ParseError.note) is in grader/parse/errors.py.
empty_answer:
  en: the answer is empty
  pt: a resposta está vazia
too_long:
  en: the answer is too long ({n} characters; at most {max})
  pt: a resposta é longa demais ({n} caracteres; no máximo {max})
too_many_tokens:
  en: the answer has too many symbols (more than {max})
  pt: a resposta tem símbolos demais (mais de {max})
too_deep:
  en: the expression is nested too deeply (more than {max} levels)
  pt: a expressão está aninhada demais (mais de {max} níveis)
too_large:
  en: the expression is too large (more than {max} parts)
  pt: a expressão é grande demais (mais de {max} partes)
degree_too_large:
  en: the degree of the expression is too large (above {max})
  pt: o grau da expressão é grande demais (acima de {max})
too_many_items:
  en: too many items (at most {max})
  pt: itens demais (no máximo {max})
exp_too_large:
  en: the exponent is too large (at most {max} on an expression with variables)
  pt: o expoente é grande demais (no máximo {max} numa expressão com variáveis)
power_too_large:
  en: this power is too large (its value would have more than {max} digits)
  pt: esta potência é grande demais (o valor teria mais de {max} dígitos)
root_too_large:
  en: the numbers under roots are too large (more than {max} digits in all)
  pt: os números sob raízes são grandes demais (mais de {max} dígitos no total)
literal_too_large:
  en: "the number '{text}' has too many digits (at most {max})"
  pt: "o número '{text}' tem dígitos demais (no máximo {max})"
literal_exp_too_large:
  en: "the power of ten in '{text}' is too large (at most {max})"
  pt: "a potência de dez em '{text}' é grande demais (no máximo {max})"
nul:
  en: the answer contains a NUL character
  pt: a resposta contém um caractere NUL
bidi:
  en: the answer contains an invisible text-direction control character (U+{code})
  pt: a resposta contém um caractere invisível de controle de direção do texto (U+{code})
control:
  en: the answer contains a control character (U+{code})
  pt: a resposta contém um caractere de controle (U+{code})
bad_char:
  en: "unexpected character '{ch}'"
  pt: "caractere inesperado '{ch}'"
quote:
  en: 'quotes are not allowed: write the math without them'
  pt: 'aspas não são permitidas: escreva a expressão sem elas'
factorial:
  en: "'!' is not allowed (factorials are not accepted)"
  pt: "'!' não é permitido (fatoriais não são aceitos)"
dot:
  en: "unexpected '.' (a decimal point needs digits on both sides)"
  pt: "'.' inesperado (um ponto decimal precisa de dígitos dos dois lados)"
vulgar_fraction:
  en: "write fractions with '/', e.g. 1/2 instead of '{ch}'"
  pt: "escreva frações com '/', por exemplo 1/2 em vez de '{ch}'"
underscore_start:
  en: a name must start with a letter
  pt: um nome deve começar com uma letra
dunder:
  en: "names cannot contain '__' ('{name}')"
  pt: "nomes não podem conter '__' ('{name}')"
trailing_underscore:
  en: "the name '{name}' ends with '_'"
  pt: "o nome '{name}' termina com '_'"
unexpected:
  en: "unexpected '{tok}'"
  pt: "'{tok}' inesperado"
incomplete:
  en: the expression ends too early
  pt: a expressão termina cedo demais
missing_close:
  en: "missing '{close}' to close the '{open}' at character {at}"
  pt: "falta '{close}' para fechar o '{open}' do caractere {at}"
indexing:
  en: "'[' right after a name looks like indexing: use '*' or '('"
  pt: "'[' logo após um nome parece indexação: use '*' ou '('"
empty_parens:
  en: empty brackets
  pt: parênteses vazios
adjacent_number:
  en: "missing operator before the number '{tok}'"
  pt: "falta um operador antes do número '{tok}'"
unknown_name:
  en: "unknown name '{name}'{allowed}"
  pt: "nome desconhecido '{name}'{allowed_pt}"
forbidden_name:
  en: "'{name}' is not allowed in an answer"
  pt: "'{name}' não é permitido numa resposta"
ambiguous_name:
  en: "the name '{name}' can be read as {a} or as {b}: write the product with '*'"
  pt: "o nome '{name}' pode ser lido como {a} ou como {b}: escreva o produto com '*'"
unknown_function:
  en: "unknown function '{name}'"
  pt: "função desconhecida '{name}'"
needs_parens:
  en: "'{name}' needs parentheses, e.g. {name}(2)"
  pt: "'{name}' precisa de parênteses, por exemplo {name}(2)"
arity:
  en: "'{name}' takes {n} argument{s}"
  pt: "'{name}' recebe {n} argumento{s}"
div_zero:
  en: division by zero
  pt: divisão por zero
undefined:
  en: the expression is undefined (such as 0/0, oo - oo or log(0))
  pt: a expressão é indefinida (como 0/0, oo - oo ou log(0))
not_evaluable:
  en: 'the expression could not be evaluated: try a simpler form'
  pt: 'não foi possível calcular a expressão: tente uma forma mais simples'
rootof_poly:
  en: the first argument of CRootOf must be a polynomial in one variable with rational coefficients
  pt: o primeiro argumento de CRootOf deve ser um polinômio numa variável com coeficientes racionais
rootof_index:
  en: the index of CRootOf must be an integer from {lo} to {hi}
  pt: o índice de CRootOf deve ser um inteiro de {lo} a {hi}
rootof_degree:
  en: the polynomial in CRootOf has too high a degree (at most {max})
  pt: o polinômio em CRootOf tem grau alto demais (no máximo {max})
rootof_coefficients:
  en: the coefficients in CRootOf are too large (more than {max} digits)
  pt: os coeficientes em CRootOf são grandes demais (mais de {max} dígitos)
pm_not_here:
  en: "'±' gives two values: it is only allowed in a list"
  pt: "'±' dá dois valores: só é permitido numa lista"
pm_twice:
  en: "only one '±' per item"
  pt: "apenas um '±' por item"
pt_commas:
  en: "ambiguous commas in '{text}': in Portuguese the comma is the decimal separator, so separate items with ';'"
  pt: "vírgulas ambíguas em '{text}': em português a vírgula é o separador decimal, então separe os itens com ';'"
list_spacing:
  en: "ambiguous '{tok}': separate the items with '{sep}', or write '{tok}' with spaces on both sides"
  pt: "'{tok}' ambíguo: separe os itens com '{sep}', ou escreva '{tok}' com espaços dos dois lados"
expected_relation:
  en: expected a comparison such as K > 0
  pt: esperava uma comparação como K > 0
one_relation:
  en: write a single comparison
  pt: escreva uma única comparação
chain_direction:
  en: a chain of comparisons must go one way, such as 0 < K < 5
  pt: uma cadeia de comparações deve ir num só sentido, como 0 < K < 5
chain_too_long:
  en: too many comparisons in one chain (at most two)
  pt: comparações demais numa cadeia (no máximo duas)
no_variable:
  en: this condition does not involve {var}
  pt: esta condição não envolve {var}
two_variables:
  en: a condition must involve a single variable ({a} and {b} found)
  pt: uma condição deve envolver uma única variável ({a} e {b} encontradas)
wrong_variable:
  en: "the condition is about '{name}', but the question asks about '{var}'"
  pt: "a condição é sobre '{name}', mas a questão pede '{var}'"
nonlinear:
  en: write the condition as {var} > number, {var} < number, ...
  pt: escreva a condição como {var} > número, {var} < número, ...
not_real:
  en: the end of an interval must be a real number
  pt: o extremo de um intervalo deve ser um número real
point_not_finite:
  en: a point of a set must be a finite real number
  pt: um ponto de um conjunto deve ser um número real finito
infinite_closed:
  en: "an infinite end must be open: use '(' or ')' next to oo"
  pt: "um extremo infinito deve ser aberto: use '(' ou ')' junto ao ∞"
reversed:
  en: the lower end of the interval is above its upper end
  pt: o extremo inferior do intervalo é maior que o superior
expected_sep:
  en: "expected '{sep}' between the ends of the interval"
  pt: "esperava '{sep}' entre os extremos do intervalo"
expected_sep_pt:
  en: "expected ';' between the ends of the interval (in Portuguese '{text}' is one decimal number)"
  pt: "esperava ';' entre os extremos do intervalo (em português '{text}' é um único número decimal)"
expected_close:
  en: "expected ')' or ']' to close the interval"
  pt: "esperava ')' ou ']' para fechar o intervalo"
comma_between_sets:
  en: "between intervals or sets use U (union) or 'and', not '{tok}'"
  pt: "entre intervalos ou conjuntos use U (união) ou 'e', não '{tok}'"
expected_set:
  en: expected an interval, a set or a condition such as K > 0
  pt: esperava um intervalo, um conjunto ou uma condição como K > 0
expected_assignment:
  en: "expected 'name = value'"
  pt: "esperava 'nome = valor'"
duplicate_assignment:
  en: "'{name}' is given more than once"
  pt: "'{name}' aparece mais de uma vez"
not_assignable:
  en: "'{name}' is a constant or a function, not a name to assign"
  pt: "'{name}' é uma constante ou função, não um nome para atribuir"
missing_item:
  en: "missing item before '{tok}'"
  pt: "falta um item antes de '{tok}'"
table_comma:
  en: "'{text}' has two readings in a table (a decimal comma, or two entries): write a decimal with a point ({point}), or two entries with a space after the comma ({two})"
  pt: "'{text}' tem duas leituras numa tabela (vírgula decimal, ou duas entradas): escreva o decimal com ponto ({point}), ou duas entradas com um espaço depois da vírgula ({two})"
ambiguous_denominator:
  en: "ambiguous denominator '{text}': it may be read in two ways; use parentheses to show what divides, as a/(b c) or (a/b) c"
  pt: "denominador ambíguo '{text}': pode ser lido de duas formas; use parênteses para mostrar o que divide, como a/(b c) ou (a/b) c"
ambiguous_exponent:
  en: "ambiguous exponent in '{text}': put the whole exponent in parentheses, as x^(a b) or x^(a) b"
  pt: "expoente ambíguo em '{text}': ponha o expoente inteiro entre parênteses, como x^(a b) ou x^(a) b"
latex_ambiguous:
  en: "ambiguous LaTeX '{text}': write the whole argument in braces, as \\sqrt{{ab}} or \\sqrt{{a}}b"
  pt: "LaTeX ambíguo '{text}': escreva o argumento inteiro entre chaves, como \\sqrt{{ab}} ou \\sqrt{{a}}b"
ambiguous_chain:
  en: "the values in '{text}' are not equal: give one value"
  pt: "os valores em '{text}' não são iguais: dê um só valor"
