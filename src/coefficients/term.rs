//! One term of a polynomial coefficient model, $`c\,\beta^i\theta^j`$: what the plain
//! polynomials ([`super::Polynomial`], eq. 214), the fitted models ([`super::fitted`]) and
//! the coefficient-file schema ([`super::schema`]) share.

/// One term $`c\,\beta^i\theta^j`$.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Term {
    /// Power of β.
    pub i: u32,
    /// Power of θ.
    pub j: u32,
    /// Coefficient.
    pub c: f64,
}
