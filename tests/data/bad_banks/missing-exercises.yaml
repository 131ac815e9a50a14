# expect: missing-exercises.yaml:2:1: top level: missing required key 'exercises'
bank: bad
title: {pt: B, en: B}
