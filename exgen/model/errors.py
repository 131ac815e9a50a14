"""Errors a user can cause: reported as one line and exit code 2, never a traceback."""


class UserError(Exception):
    """Bad input from a user (a polynomial, a bank, a command line).

    The message is a single line meant for a person; `where` is an optional
    location prefix such as ``banks/routh.yaml:12:5``.
    """

    def __init__(self, message: str, where: str | None = None):
        self.message = message
        self.where = where
        super().__init__(f"{where}: {message}" if where else message)
