//! The one registry of audit checks, in report order.
//!
//! A new formulation adds its `CHECKS` slice here; every consumer (tests, CLI, book,
//! golden tables) picks it up.

use super::Check;

/// Every check's group, in order.
pub fn groups() -> [&'static [Check]; 6] {
    [
        super::frames::CHECKS,
        crate::formulation::costa3d::checks::CHECKS,
        crate::formulation::costa3d::motion_checks::CHECKS,
        crate::flutter::checks::CHECKS,
        crate::windtunnel::checks::CHECKS,
        crate::bridge::checks::CHECKS,
    ]
}

/// Every check.
pub fn all() -> Vec<&'static Check> {
    groups().into_iter().flat_map(|g| g.iter()).collect()
}

/// A check by id.
pub fn by_id(id: &str) -> Option<&'static Check> {
    all().into_iter().find(|c| c.id == id)
}

#[cfg(test)]
mod tests {
    #[test]
    fn ids_are_unique() {
        let ids: Vec<_> = super::all().iter().map(|c| c.id).collect();
        let set: std::collections::BTreeSet<_> = ids.iter().collect();
        assert_eq!(ids.len(), set.len());
    }
}
