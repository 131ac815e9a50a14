"""The golden snapshot: every field of 1,400 seeded variants, hashed.

    python tools/golden.py            # compare with tests/data/golden/variants.json
    python tools/golden.py --write    # regenerate it (only when a change of output is intended)

Each shipped bank's exercises (35) are drawn for 40 students with a fixed course seed and set
id, exactly as `exgen generate` draws a first attempt (oracles included). Each Variant is turned
into canonical JSON (every dataclass field, figure data included, keys sorted, floats by repr)
and hashed with SHA-256. A refactoring that claims to change no behaviour must leave every hash
as it was. To see what changed, write the canonical texts before and after with
`--texts FILE` and diff them.

Only the public names `load_bank`, `shipped_banks` and `draw_variant` are used, so that the
script runs unchanged before and after a move of modules.
"""

from __future__ import annotations

import argparse
import dataclasses
import hashlib
import json
import os
import sys
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
SNAPSHOT = REPO / "tests" / "data" / "golden" / "variants.json"
STUDENTS = 40
COURSE_SEED = "golden-snapshot"
SET_ID = "golden"


def plain(value):
    """A JSON-ready copy of a Variant (dataclasses, tuples, dicts, floats by repr)."""
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return {f.name: plain(getattr(value, f.name)) for f in dataclasses.fields(value)}
    if isinstance(value, dict):
        return {str(k): plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [plain(v) for v in value]
    if isinstance(value, float):
        return repr(value)
    if value is None or isinstance(value, (bool, int, str)):
        return value
    return f"{type(value).__name__}:{value!r}"


def canonical_json(variant) -> str:
    return json.dumps(plain(variant), sort_keys=True, ensure_ascii=False, separators=(",", ":"))


def _bank_paths() -> list[Path]:
    return sorted((REPO / "banks").glob("*.yaml"))


def _exercise(bank_file: str, exercise_id: str):
    from exgen.bank import load_bank

    bank = load_bank(REPO / "banks" / bank_file)
    return next(ex for ex in bank.exercises if ex.id == exercise_id)


def _draw(job: tuple[str, str]) -> list[tuple[str, str, str]]:
    """(bank file, exercise id) -> [(student, sha256, canonical json)] for every student."""
    from exgen.sampling import draw_variant

    bank_file, exercise_id = job
    ex = _exercise(bank_file, exercise_id)
    out = []
    for i in range(STUDENTS):
        student = f"s{i:03d}"
        draw = draw_variant(ex, course_seed=COURSE_SEED, set_id=SET_ID, student_id=student)
        text = canonical_json(draw.variant)
        out.append((student, hashlib.sha256(text.encode("utf-8")).hexdigest(), text))
    return out


def snapshot(jobs: int) -> tuple[dict, dict]:
    """{"bank/exercise": {student: hash}}, and the canonical texts by the same keys."""
    from exgen.bank import load_bank

    work = []
    for path in _bank_paths():
        for ex in load_bank(path).exercises:
            work.append((path.name, ex.id))
    with ProcessPoolExecutor(max_workers=jobs) as pool:
        results = list(pool.map(_draw, work))
    hashes, texts = {}, {}
    for (bank_file, exercise_id), rows in zip(work, results):
        name = f"{bank_file}/{exercise_id}"
        hashes[name] = {student: digest for student, digest, _ in rows}
        texts[name] = {student: text for student, _, text in rows}
    return hashes, texts


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--write", action="store_true", help="rewrite the snapshot")
    parser.add_argument("--jobs", type=int, default=min(2, os.cpu_count() or 1))
    parser.add_argument("--texts", type=Path, help="also write every variant's canonical JSON here (JSON lines)")
    args = parser.parse_args(argv)

    hashes, texts = snapshot(args.jobs)
    count = sum(len(v) for v in hashes.values())
    if args.texts:
        with open(args.texts, "w", encoding="utf-8") as f:
            for name in sorted(texts):
                for student, text in sorted(texts[name].items()):
                    f.write(json.dumps({"exercise": name, "student": student, "variant": json.loads(text)},
                                       sort_keys=True, ensure_ascii=False) + "\n")
    if args.write:
        SNAPSHOT.parent.mkdir(parents=True, exist_ok=True)
        body = {"course_seed": COURSE_SEED, "set_id": SET_ID, "students": STUDENTS, "variants": hashes}
        SNAPSHOT.write_text(json.dumps(body, indent=1, sort_keys=True) + "\n", encoding="utf-8")
        print(f"wrote {SNAPSHOT.relative_to(REPO)}: {len(hashes)} exercises, {count} variants")
        return 0
    recorded = json.loads(SNAPSHOT.read_text(encoding="utf-8"))["variants"]
    new = sorted(set(hashes) - set(recorded))  # exercises added since the snapshot: not compared
    changed = [(name, student) for name in sorted(recorded)
               for student in sorted(set(recorded[name]) | set(hashes.get(name, {})))
               if recorded[name].get(student) != hashes.get(name, {}).get(student)]
    compared = sum(len(recorded[name]) for name in recorded)
    if new:
        print(f"golden snapshot: {len(new)} exercises not in the snapshot, not compared: {', '.join(new)}")
    if not changed:
        print(f"golden snapshot: {compared} variants of {len(recorded)} exercises identical")
        return 0
    print(f"golden snapshot: {len(changed)} of {compared} variants differ", file=sys.stderr)
    for name, student in changed[:10]:
        print(f"  {name} {student}", file=sys.stderr)
    return 1


if __name__ == "__main__":
    sys.exit(main())
