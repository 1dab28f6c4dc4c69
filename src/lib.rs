//! skewwind — a theory auditor for the skew-wind buffeting of long-span bridges.
//!
//! The derivations are in the book (`bash scripts/build-book.sh`, then open
//! `docs/book/index.html`). Maths render offline with KaTeX, e.g. the rotation
//! $`T_{GwLs} = R_Z(\beta+\pi/2)\,R_Y(-\theta)`$ from wind to global axes.
