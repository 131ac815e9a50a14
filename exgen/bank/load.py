"""Load banks and set recipes from their files, and make a set of every exercise of some banks."""

from __future__ import annotations

import os
from dataclasses import replace
from pathlib import Path

from exgen.bank.compile import compile_exercise
from exgen.bank.marks import Doc, did_you_mean, load_yaml
from exgen.bank.model import Bank, SetEntry, SetRecipe
from exgen.bank.schema import DEFAULT_LANGUAGES, LANGUAGES, bank_schema, check_schema, describe_value, set_schema
from exgen.bank.trust import TRUSTED
from exgen.model.errors import UserError


def _languages(doc: Doc, data: dict) -> tuple[str, ...]:
    langs = data.get("languages") if isinstance(data, dict) else None
    if isinstance(langs, list) and langs and all(isinstance(x, str) and x in LANGUAGES for x in langs):
        return tuple(dict.fromkeys(langs))
    return DEFAULT_LANGUAGES


def _checked(doc: Doc, schema_of, expected: str) -> tuple[dict, tuple[str, ...]]:
    """The document's top-level mapping and its languages, once its schema holds."""
    data = doc.data
    if not isinstance(data, dict):
        raise doc.error((), f"expected {expected}, got {describe_value(data)}")
    langs = _languages(doc, data)
    check_schema(doc, data, schema_of(langs))
    return data, langs

def _bank_from_doc(doc: Doc, file: Path) -> Bank:
    data, langs = _checked(doc, bank_schema, "a bank (a mapping with keys bank, exercises)")
    bank_id = data["bank"]
    seen: dict[str, int] = {}
    exercises = []
    for i, raw in enumerate(data["exercises"]):
        eid = raw["id"]
        if eid in seen:
            raise doc.error(
                ("exercises", i, "id"), f"duplicate exercise id '{eid}' (first at line {doc.line_of(('exercises', seen[eid], 'id'))})"
            )
        seen[eid] = i
        exercises.append(compile_exercise(doc, bank_id, langs, i, raw, doc.file))
    return Bank(
        id=bank_id,
        path=doc.file,
        file=file,
        title=data.get("title") or {lang: bank_id for lang in langs},
        description=data.get("description") or {},
        languages=langs,
        exercises=tuple(exercises),
    )


_BANK_CACHE: dict[tuple, Bank] = {}


def load_bank(path: str | os.PathLike) -> Bank:
    """Load and validate one bank; every problem is a one-line BankError/UserError."""
    doc = load_yaml(path)
    if isinstance(doc.data, dict) and "set" in doc.data and "bank" not in doc.data:
        raise doc.error((), "this is a set recipe (key 'set'), expected a bank (key 'bank')", key=True)
    return _bank_from_doc(doc, Path(path).resolve())


def _load_bank_cached(path: Path) -> Bank:
    try:
        st = path.stat()
        key = (str(path.resolve()), st.st_mtime_ns, st.st_size, TRUSTED.get())
    except OSError:
        return load_bank(path)
    bank = _BANK_CACHE.get(key)
    if bank is None:
        bank = load_bank(path)
        _BANK_CACHE[key] = bank
    return bank


def _resolve_bank_file(base_dir: Path, name: str) -> Path | None:
    cands = [base_dir / name]
    if not name.endswith((".yaml", ".yml")):
        cands += [base_dir / (name + ".yaml"), base_dir / (name + ".yml")]
    for c in cands:
        if c.is_file():
            return c
    return None


def _set_from_doc(doc: Doc, file: Path) -> SetRecipe:
    data, langs = _checked(doc, set_schema, "a set recipe (a mapping with keys set, title, exercises)")
    entries = []
    ids: dict[str, int] = {}
    for i, raw in enumerate(data["exercises"]):
        base = ("exercises", i)
        bank_file = _resolve_bank_file(file.parent, raw["bank"])
        if bank_file is None:
            raise doc.error(base + ("bank",), f"no bank file '{raw['bank']}' (a path relative to this set's folder)")
        bank = _load_bank_cached(bank_file)
        try:
            ex = bank.exercise(raw["exercise"])
        except KeyError:
            known = [e.id for e in bank.exercises]
            raise doc.error(
                base + ("exercise",),
                f"bank {bank.id} has no exercise '{raw['exercise']}' (expected one of: {', '.join(known)}){did_you_mean(raw['exercise'], known)}",
            ) from None
        missing = [lang for lang in langs if lang not in bank.languages]
        if missing:
            raise doc.error(base + ("bank",), f"bank {bank.id} has no '{missing[0]}' text (its languages: {', '.join(bank.languages)})")
        eid = raw.get("id", ex.id)
        if eid in ids:
            raise doc.error(
                base + ("id" if "id" in raw else "exercise",),
                f"exercise id '{eid}' is already used at line {doc.line_of(('exercises', ids[eid]))}; give this one an 'id:'",
            )
        ids[eid] = i
        questions = {q: dict(v) for q, v in ex.spec.questions.items()}
        for qid, pts in (raw.get("points") or {}).items():
            if qid not in questions:
                raise doc.error(
                    base + ("points", qid),
                    f"exercise {ex.id} has no question '{qid}' (expected one of: {', '.join(questions)})",
                    key=True,
                )
            questions[qid]["points"] = float(pts)
        spec = replace(ex.spec, id=eid, questions=questions, languages=tuple(langs),
                       title={lang: ex.spec.title[lang] for lang in langs},
                       statement={lang: ex.spec.statement[lang] for lang in langs})
        entries.append(SetEntry(exercise=replace(ex, spec=spec), bank=bank, where=doc.where(base)))
    seed = data.get("seed")
    return SetRecipe(
        id=data["set"],
        title={lang: data["title"][lang] for lang in langs},
        languages=tuple(langs),
        seed=None if seed is None else str(seed),
        entries=tuple(entries),
        path=doc.file,
    )


def load_set(path: str | os.PathLike, trusted: bool = False) -> SetRecipe:
    """Load and validate a set recipe and its banks; ``trusted`` skips the schema and template
    checks (for files exgen wrote from validated banks: see ``TRUSTED``)."""
    if trusted:
        token = TRUSTED.set(True)
        try:
            return load_set(path)
        finally:
            TRUSTED.reset(token)
    doc = load_yaml(path)
    if isinstance(doc.data, dict) and "bank" in doc.data and "set" not in doc.data:
        raise doc.error((), "this is a bank (key 'bank'), expected a set recipe (key 'set')")
    return _set_from_doc(doc, Path(path).resolve())


def load_any(path: str | os.PathLike) -> Bank | SetRecipe:
    """A bank or a set recipe, told apart by the top-level key ``bank`` or ``set``."""
    doc = load_yaml(path)
    data = doc.data
    if isinstance(data, dict) and "set" in data and "bank" not in data:
        return _set_from_doc(doc, Path(path).resolve())
    if isinstance(data, dict) and "bank" in data:
        return _bank_from_doc(doc, Path(path).resolve())
    raise doc.error(
        (),
        "expected a bank (a mapping with key 'bank') or a set recipe (a mapping with key 'set'), "
        f"got {describe_value(data) if not isinstance(data, dict) else 'neither key'}",
    )


def recipe_from_banks(banks: list[Bank], languages=None) -> SetRecipe:
    """A set of every exercise of the given banks (``exgen generate banks/routh.yaml``)."""
    if not banks:
        raise UserError("no bank given")
    langs = tuple(languages) if languages else tuple(
        lang for lang in banks[0].languages if all(lang in b.languages for b in banks)
    )
    if not langs:
        raise UserError("these banks share no language")
    entries = []
    ids: dict[str, str] = {}
    for bank in banks:
        for ex in bank.exercises:
            eid = ex.id if len(banks) == 1 else f"{bank.id}.{ex.id}"
            if eid in ids:
                raise UserError(f"exercise id '{eid}' appears in {ids[eid]} and {bank.path}", bank.path)
            ids[eid] = bank.path
            spec = replace(ex.spec, id=eid, languages=langs,
                           title={lang: ex.spec.title[lang] for lang in langs},
                           statement={lang: ex.spec.statement[lang] for lang in langs})
            entries.append(SetEntry(exercise=replace(ex, spec=spec), bank=bank, where=ex.where))
    set_id = "+".join(b.id for b in banks)
    title = {lang: " + ".join(b.title.get(lang, b.id) for b in banks) for lang in langs}
    return SetRecipe(id=set_id, title=title, languages=langs, seed=None, entries=tuple(entries))
