# expect: neither-bank-nor-set.yaml:2:1: top level: expected a bank (a mapping with key 'bank') or a set recipe (a mapping with key 'set'), got neither key
title: {pt: Semana, en: Week}
exercises: []
