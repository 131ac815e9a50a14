"""A Python re-implementation of some of Moodle's own rules, for the tests of exgen/grader.

Pinned release: **Moodle 4.5.15 (Build: 20261005)**, ``$version = 2024100715.00``, branch ``405``,
read from ``version.php`` of the public repository moodle/moodle at commit
``215f44380bdc3ccf852a3a22e34f8423ff64033a`` (the "Moodle release 4.5.15" commit).

How the sources were read (so that a reviewer can judge each port):

- The store of moodle/moodle keeps each file version under the commit that introduced that
  content; a release commit only touches ``version.php``, so no other file is stored at
  ``215f4438`` and the store cannot list a file's versions. Each module therefore names, in its
  docstrings, the stored file version it was written from (path and commit). Where the newest
  version reachable on the root (4.x) path is older than 4.5, the port follows the version on the
  ``public/`` path (5.1+, where main moved every file in 2025) *and* is checked against Moodle's
  own 4.4+/4.5 PHPUnit tests, which pin the behaviour; where the two agree on a function, that
  function did not change in between, so 4.5.15 has it too. The few places where only a 4.5
  snapshot kept by a third party (paulkennethsq1/hrsq1, "4.5.6 (Build: 20250811)") or Moodle's
  tests could decide are said where they are ported.
- Nothing here is PHP: every function is written in Python from reading Moodle's, and cites it.
- Language strings: ``lang/en`` of moodle/moodle. The pt_br strings are not in moodle/moodle
  (language packs are built by AMOS and downloaded into the site's dataroot); they were read from
  copies of the pt_br pack kept in other repositories (see ``langs``), versions 3.5 and 3.11, so
  the pt_br headers are the best available, not a pinned 4.5 pack.

Modules: ``cloze`` (multianswer extraction, validation, grading, summary), ``numerical``,
``shortanswer``, ``multichoice``, ``responses_report``, ``grade_import``, ``xml_format``,
``langs`` (strings), ``php`` (the few PHP library behaviours the ports need).
"""

MOODLE_RELEASE = "4.5.15 (Build: 20261005)"
MOODLE_VERSION = "2024100715.00"
MOODLE_BRANCH = "405"
MOODLE_COMMIT = "215f44380bdc3ccf852a3a22e34f8423ff64033a"

__all__ = ["MOODLE_RELEASE", "MOODLE_VERSION", "MOODLE_BRANCH", "MOODLE_COMMIT"]
