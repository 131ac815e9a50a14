# expect: template-block-undefined.yaml:18:38: exercises[0].statement.en: undefined template variable 'raiz' (expected one of: lang, p, params, root, word)
bank: bad
exercises:
  - id: ex1
    kind: toy
    title: {pt: Título, en: Title}
    params:
      a: {int: [1, 9]}
    setup:
      p: "s + a"
    questions:
      root: 1
    statement:
      pt: "$p(s) = {{ p }}$"
      en: |
        Let $p(s) = {{ p }}$.

        {% if lang == "en" %}Find {{ raiz }}.{% endif %}
