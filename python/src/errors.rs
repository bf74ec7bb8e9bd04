//! `servolab.InputError`: bad input, with the CLI's one-line message.

use pyo3::create_exception;
use pyo3::exceptions::PyValueError;
use pyo3::PyErr;

create_exception!(
    servolab,
    InputError,
    PyValueError,
    "Bad input: a malformed file, an impossible value, a wrong length. The message is the \
     command line's one line, naming the file, line or key and what was expected."
);

/// Any displayable library error as an [`InputError`].
pub fn input(e: impl std::fmt::Display) -> PyErr {
    InputError::new_err(e.to_string())
}
