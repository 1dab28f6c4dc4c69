//! skewwind — a theory auditor for the skew-wind buffeting of long-span bridges.
pub mod bridge;
