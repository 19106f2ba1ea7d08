# SPDX-License-Identifier: GPL-3.0-or-later
"""Exceptions: one class per sqw_status, each carrying the C status and message."""


class SqwellError(Exception):
    """A libsqwell call failed.  `status` is the C sqw_status (an int),
    `message` the library's message (it names the parameter and the
    accepted range)."""

    status = None

    def __init__(self, message, status=None):
        super().__init__(message)
        self.message = message
        if status is not None:
            self.status = status


class InvalidArgument(SqwellError, ValueError):
    """SQW_EINVAL: an argument is out of range, NaN, Inf or not one of the
    accepted names."""
    status = 1


class NoSolution(SqwellError):
    """SQW_ENOSOL: no solution exists (e.g. no steady state at this T)."""
    status = 2


class ConvergenceError(SqwellError, ArithmeticError):
    """SQW_ENOCONV: a numerical method did not reach its tolerance."""
    status = 3


class OutOfMemory(SqwellError, MemoryError):
    """SQW_ENOMEM: the library ran out of memory."""
    status = 4


class RangeError(SqwellError, OverflowError):
    """SQW_ERANGE: a result is not representable."""
    status = 5


class FileError(SqwellError, OSError):
    """SQW_EIO: a file could not be written (the old one is left as it was)."""
    status = 6


BY_STATUS = {c.status: c for c in (InvalidArgument, NoSolution, ConvergenceError,
                                   OutOfMemory, RangeError, FileError)}


def from_status(status, message):
    """The exception for a failing status (an unknown one is SqwellError)."""
    cls = BY_STATUS.get(status, SqwellError)
    return cls(message or "status %d" % status, status)
