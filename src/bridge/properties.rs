//! Structural properties of Tables 2–3: the `steel`, `girder`, `column`, `pontoon`,
//! `supports` and `rayleigh` objects of the bridge model file
//! (`data/bridge/bjornafjord.json`, [`super::model_file`]).

use serde::{Deserialize, Serialize};

use super::element::BeamSection;
use super::error::BridgeError;

/// Steel (Table 2).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Steel {
    /// Table the values come from.
    pub table: String,
    /// $`E`$ (Pa).
    pub youngs_modulus: f64,
    /// $`G`$ (Pa).
    pub shear_modulus: f64,
}

/// Girder section (Table 2).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct GirderProps {
    /// Table the values come from.
    pub table: String,
    /// Deck width $`B`$ (m) (31): the torsion's edge lever $`B/2`$ when a mode's dominant
    /// DOF is chosen.
    pub width: f64,
    /// Deck depth (m) (3.5), informative.
    #[serde(default)]
    pub height: Option<f64>,
    /// $`A`$ (m²).
    pub area: f64,
    /// $`I_y`$ (m⁴).
    pub iy: f64,
    /// $`I_z`$ (m⁴).
    pub iz: f64,
    /// $`J`$ (m⁴).
    pub j: f64,
    /// DL + SDL (kg/m).
    pub mass_per_length: f64,
    /// Shear-centre $`e_y`$ relative to the centroid (m), the thesis' convention (below
    /// eq. 188); [`BeamSection::ey`] is its negative.
    pub shear_centre_ey: f64,
    /// Shear-centre $`e_z`$ relative to the centroid (m), the thesis' convention;
    /// [`BeamSection::ez`] is its negative.
    pub shear_centre_ez: f64,
}

/// Column section (Table 2).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct ColumnProps {
    /// Table the values come from.
    pub table: String,
    /// Outer diameter (m) (7.16), informative.
    #[serde(default)]
    pub diameter: Option<f64>,
    /// $`A`$ (m²).
    pub area: f64,
    /// $`I_y`$ (m⁴).
    pub iy: f64,
    /// $`I_z`$ (m⁴).
    pub iz: f64,
    /// $`J`$ (m⁴).
    pub j: f64,
    /// Mass per length (kg/m).
    pub mass_per_length: f64,
}

/// Pontoon self-mass and hydrostatic stiffness (Table 3, pontoon local axes).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct PontoonProps {
    /// Table the values come from.
    pub table: String,
    /// Diagonal mass: kg for x, y, z; kg m² for rx, ry, rz.
    pub mass: [f64; 6],
    /// Diagonal hydrostatic stiffness: N/m and N m/rad.
    pub hydrostatic_stiffness: [f64; 6],
}

/// End supports (Section 4.2.1).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct SupportProps {
    /// Where this is stated.
    pub section: String,
    /// Spring stiffness of the "fixed" ends (10¹⁵).
    pub spring_stiffness: f64,
}

/// Rayleigh damping specification (eqs 195–196).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct RayleighProps {
    /// Where this is stated.
    pub section: String,
    /// Damping ratio at both periods.
    pub damping_ratio: f64,
    /// First period (s).
    pub period_1: f64,
    /// Second period (s).
    pub period_2: f64,
}

/// All structural properties.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct BridgeProperties {
    /// Provenance.
    pub source: String,
    /// Steel.
    pub steel: Steel,
    /// Girder.
    pub girder: GirderProps,
    /// Columns.
    pub column: ColumnProps,
    /// Pontoons.
    pub pontoon: PontoonProps,
    /// Supports.
    pub supports: SupportProps,
    /// Rayleigh damping.
    pub rayleigh: RayleighProps,
}

impl BridgeProperties {
    /// Parse a property file.
    pub fn from_json_str(text: &str, path: &str) -> Result<Self, BridgeError> {
        let p: Self = serde_json::from_str(text).map_err(|source| BridgeError::Json {
            path: path.to_string(),
            source,
        })?;
        p.validate()?;
        Ok(p)
    }

    /// Reject non-physical values.
    pub fn validate(&self) -> Result<(), BridgeError> {
        self.girder_section()?.validate()?;
        self.column_section()?.validate()?;
        for (i, v) in self.pontoon.mass.iter().enumerate() {
            if !(v.is_finite() && *v > 0.0) {
                return Err(BridgeError::property(
                    format!("pontoon.mass[{i}]"),
                    format!("must be > 0, got {v}"),
                ));
            }
        }
        for (i, v) in self.pontoon.hydrostatic_stiffness.iter().enumerate() {
            if !(v.is_finite() && *v >= 0.0) {
                return Err(BridgeError::property(
                    format!("pontoon.hydrostatic_stiffness[{i}]"),
                    format!("must be >= 0, got {v}"),
                ));
            }
        }
        let k = self.supports.spring_stiffness;
        if !(k.is_finite() && k > 0.0) {
            return Err(BridgeError::property(
                "supports.spring_stiffness",
                format!("must be > 0, got {k}"),
            ));
        }
        Ok(())
    }

    /// The girder as a [`BeamSection`]; polar mass inertia about the mass centre
    /// $`I_c = m (I_y + I_z)/A`$ (the rule of the thesis author's companion code,
    /// `mass_and_stiffness_matrix.py` of github.com/costabm/floating_bridge_inhomogeneous_skew_winds:
    /// "I0 = Iy + Iz" with the linear mass), referred to the shear centre
    /// ([`BeamSection::torsional_mass_about_reference`]; equal to $`I_c`$ at zero eccentricity).
    pub fn girder_section(&self) -> Result<BeamSection, BridgeError> {
        let g = &self.girder;
        if g.area.is_nan() || g.area <= 0.0 {
            return Err(BridgeError::property("girder.area", "must be > 0"));
        }
        let i_c = g.mass_per_length * (g.iy + g.iz) / g.area;
        let sec = BeamSection {
            e: self.steel.youngs_modulus,
            g: self.steel.shear_modulus,
            area: g.area,
            iy: g.iy,
            iz: g.iz,
            j: g.j,
            mass_per_length: [g.mass_per_length; 3],
            torsional_mass_per_length: i_c,
            // BeamSection takes the centroid relative to the shear centre
            ey: -g.shear_centre_ey,
            ez: -g.shear_centre_ez,
        };
        Ok(BeamSection {
            torsional_mass_per_length: sec.torsional_mass_about_reference(i_c),
            ..sec
        })
    }

    /// The column as a [`BeamSection`]; $`m_\theta = m (I_y + I_z)/A`$.
    pub fn column_section(&self) -> Result<BeamSection, BridgeError> {
        let c = &self.column;
        if c.area.is_nan() || c.area <= 0.0 {
            return Err(BridgeError::property("column.area", "must be > 0"));
        }
        Ok(BeamSection {
            e: self.steel.youngs_modulus,
            g: self.steel.shear_modulus,
            area: c.area,
            iy: c.iy,
            iz: c.iz,
            j: c.j,
            mass_per_length: [c.mass_per_length; 3],
            torsional_mass_per_length: c.mass_per_length * (c.iy + c.iz) / c.area,
            ey: 0.0,
            ez: 0.0,
        })
    }
}
