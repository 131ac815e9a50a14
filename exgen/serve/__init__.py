"""`exgen serve OUT`: a self-check page for the students of a set written by `exgen generate`.

A student logs in with their id and the access code printed on their sheet, sees their own
variant (math as MathML, figures), types an answer, sees what was understood and checks it:
verdict and feedback, never the expected value. The instructor sees the attempts per question
and downloads grades in `grader grade`'s layout. Modules, from the entry point down:

    command      the `serve` subcommand: read OUT, build the app, run uvicorn
    app          the Starlette application: routes, middleware, error pages
    student      the student's pages and their JSON API (preview, check)
    instructor   the instructor's dashboard, charts, settings, grades download
    security     sessions, CSRF, body-size limit, rate limits, error pages without tracebacks
    grading      the bounded sandbox pools that grade through `grader` only
    sheets       the Markdown sheets of OUT as HTML with MathML, split at each question
    storage      SQLite in OUT (WAL, synchronous=FULL): attempts, sessions, settings
    course       what OUT holds: the key, the access secret, the sheets and figures
    texts        the page's words in Portuguese and English (texts.yaml)
"""
