//! What a failed request answers: a JSON body `{"error": message, "kind": …, "argument": …}`
//! and its status. The front door's input errors (`api::ErrorKind::Input`) answer `400` with
//! the message the CLI gives (request arguments named as the JSON fields are); a full queue or a
//! passed time limit answers `503` with `Retry-After`; only a failure of sitstand itself is a
//! `500`.

use axum::http::{header, HeaderValue, StatusCode};
use axum::response::{IntoResponse, Response};
use serde::Serialize;
use sitstand::api::{self, ErrorKind};

use crate::gate::Refused;

/// Seconds a client is asked to wait before trying again after a `503`.
pub const RETRY_AFTER_S: u64 = 2;

#[derive(Debug, Clone, PartialEq)]
pub enum ApiError {
    /// Bad input: 400 (or `status`, e.g. 413 for a body too large, 404 for no such page).
    Input {
        status: StatusCode,
        message: String,
        argument: Option<String>,
    },
    /// Every worker busy and the queue full, or the time limit passed: 503.
    Unavailable { message: String },
    /// sitstand failed: 500.
    Internal { message: String },
}

#[derive(Serialize)]
struct Body<'a> {
    error: &'a str,
    kind: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    argument: Option<&'a str>,
}

impl ApiError {
    pub fn input(message: impl Into<String>) -> ApiError {
        ApiError::Input {
            status: StatusCode::BAD_REQUEST,
            message: message.into(),
            argument: None,
        }
    }

    pub fn input_about(argument: &str, message: impl Into<String>) -> ApiError {
        ApiError::Input {
            status: StatusCode::BAD_REQUEST,
            message: message.into(),
            argument: Some(argument.to_string()),
        }
    }

    pub fn status(&self) -> StatusCode {
        match self {
            ApiError::Input { status, .. } => *status,
            ApiError::Unavailable { .. } => StatusCode::SERVICE_UNAVAILABLE,
            ApiError::Internal { .. } => StatusCode::INTERNAL_SERVER_ERROR,
        }
    }

    pub fn message(&self) -> &str {
        match self {
            ApiError::Input { message, .. }
            | ApiError::Unavailable { message }
            | ApiError::Internal { message } => message,
        }
    }
}

impl From<api::Error> for ApiError {
    fn from(e: api::Error) -> ApiError {
        match e.kind() {
            ErrorKind::Input => ApiError::Input {
                status: StatusCode::BAD_REQUEST,
                message: e.to_string(),
                argument: e.argument().map(str::to_string),
            },
            ErrorKind::Cancelled => ApiError::Unavailable {
                message: "the computation was stopped at the server's time limit; try again".into(),
            },
            ErrorKind::Runtime => ApiError::Internal {
                message: e.to_string(),
            },
        }
    }
}

impl From<Refused> for ApiError {
    fn from(r: Refused) -> ApiError {
        match r {
            Refused::Busy => ApiError::Unavailable {
                message: format!(
                    "the server is busy (every worker computing and the queue full); try again in {RETRY_AFTER_S} s"
                ),
            },
            Refused::TimeLimit(d) => ApiError::Unavailable {
                message: format!(
                    "the request took longer than the server's time limit of {} s (waiting included) and was stopped; try again, or ask for less (fewer trials, a coarser grid)",
                    d.as_secs_f64()
                ),
            },
            Refused::Failed(e) => e.into(),
        }
    }
}

impl From<sitstand_report::ReportError> for ApiError {
    fn from(e: sitstand_report::ReportError) -> ApiError {
        ApiError::Internal {
            message: e.to_string(),
        }
    }
}

impl IntoResponse for ApiError {
    fn into_response(self) -> Response {
        let (kind, argument) = match &self {
            ApiError::Input { argument, .. } => ("input", argument.as_deref()),
            ApiError::Unavailable { .. } => ("unavailable", None),
            ApiError::Internal { .. } => ("internal", None),
        };
        let body = serde_json::to_vec(&Body {
            error: self.message(),
            kind,
            argument,
        })
        .unwrap_or_else(|_| b"{\"error\":\"error\",\"kind\":\"internal\"}".to_vec());
        let mut r = (
            self.status(),
            [(header::CONTENT_TYPE, "application/json")],
            body,
        )
            .into_response();
        if let ApiError::Unavailable { .. } = self {
            r.headers_mut().insert(
                header::RETRY_AFTER,
                HeaderValue::from_str(&RETRY_AFTER_S.to_string()).expect("digits"),
            );
        }
        r
    }
}
