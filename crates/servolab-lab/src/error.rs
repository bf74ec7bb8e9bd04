//! The API's errors: a status and the CLI's one-line message, sent as `{"error": "…"}`.

use axum::http::StatusCode;
use axum::response::{IntoResponse, Response};
use serde_json::json;

/// A request the lab refuses: 400 (bad input), 404 (no such path or file under the lab's
/// folder), 413 (a body over [`crate::MAX_BODY`]) or 500 (a failure of the server itself).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{message}")]
pub struct ApiError {
    /// The HTTP status.
    pub status: StatusCode,
    /// One line: the key or file, what was expected and what came.
    pub message: String,
}

impl ApiError {
    /// 400 with `message`.
    pub fn bad(message: impl std::fmt::Display) -> Self {
        Self { status: StatusCode::BAD_REQUEST, message: one_line(&message.to_string()) }
    }

    /// 404 with `message`.
    pub fn not_found(message: impl std::fmt::Display) -> Self {
        Self { status: StatusCode::NOT_FOUND, message: one_line(&message.to_string()) }
    }

    /// 500 with `message`.
    pub fn internal(message: impl std::fmt::Display) -> Self {
        Self { status: StatusCode::INTERNAL_SERVER_ERROR, message: one_line(&message.to_string()) }
    }
}

/// `text`'s non-empty lines joined by "; " (as the CLI prints an error).
pub fn one_line(text: &str) -> String {
    text.lines().map(str::trim).filter(|l| !l.is_empty()).collect::<Vec<_>>().join("; ")
}

impl IntoResponse for ApiError {
    fn into_response(self) -> Response {
        (self.status, axum::Json(json!({ "error": self.message }))).into_response()
    }
}
