//! Audit checks of the 2D approach (Sec. 3.6.1–3.6.3, eqs 118–156).
//!
//! The printed forms are audited outside the ±90° band only (restriction `costa2d-band`):
//! inside it the formulation computes the band rule, checked by `costa2d.band_rule`. Each
//! sample draws a drag reference height H from {0.7, 3.5, 31} m (every result must be
//! independent of it).

use super::*;
use crate::check::{max_err, rel_err, Check, Erratum, ErratumKind, Measure, Measured, Run, Sample};
use crate::formulation::at_rest::{self, finite_motion, value_and_jacobians, D6};
use crate::formulation::kinematics;
use crate::formulation::{second_order, DynFormulation};
use crate::frames::normal_plane::{theta_yz_arcsin, theta_yz_printed, u_yz_ratio_printed};
use crate::frames::{angles_from_wind, t_gw_ls};
use crate::setting::{Section, DEFAULT_B, DEFAULT_RHO};
use nalgebra::Matrix3x2;
use rand::Rng;
use std::f64::consts::PI;

const TOL: f64 = 1e-10;

/// The drag reference heights drawn by the checks (m).
const HEIGHTS: [f64; 3] = [0.7, 3.5, 31.0];

/// The sample's setting with a random H.
fn with_h(s: &Sample) -> Result<Setting<'_>> {
    let h = HEIGHTS[s.rng().random_range(0..HEIGHTS.len())];
    Ok(Setting {
        section: Section::new(DEFAULT_RHO, DEFAULT_B, h)?,
        ..s.setting()
    })
}

/// The sample's setting with a random H, or `None` inside the band.
fn outside(s: &Sample) -> Result<Option<Setting<'_>>> {
    if band::in_band(&s.wind) {
        return Ok(None);
    }
    with_h(s).map(Some)
}

fn measured(p: &[f64], e: &[f64]) -> Option<Measured> {
    Some(Measured::printed(rel_err(p, e)))
}

/// A clarification's measurement: the other reading as "printed", the reading as
/// "corrected".
fn clarified(literal: &[f64], reading: &[f64], e: &[f64]) -> Option<Measured> {
    Some(Measured {
        printed: rel_err(literal, e),
        corrected: Some(rel_err(reading, e)),
    })
}

/// 20 % turbulence along the sample's direction.
fn finite_turbulence(s: &Sample) -> Vector3<f64> {
    s.direction * (0.2 * s.wind.u())
}

/// The projection quantities of a wind by the printed arcsin form (eqs 118–123, 127 with
/// the side from cos β of the wind's own angles) and by the geometric atan2 form.
fn projection_lists(u: &Vector3<f64>) -> Result<(Vec<f64>, Vec<f64>)> {
    let p = project(u)?;
    let ang = angles_from_wind(u)?;
    let th_p = theta_yz_arcsin(u);
    let s_p = normal_plane::side(ang.beta);
    let uyz_p = (u[1] * u[1] + u[2] * u[2]).sqrt();
    Ok((
        vec![th_p.sin(), th_p.cos(), uyz_p, s_p],
        vec![p.theta_yz.sin(), p.theta_yz.cos(), p.u_yz, p.side],
    ))
}

fn check_projection(s: &Sample) -> Result<Option<Measured>> {
    let Some(st) = outside(s)? else {
        return Ok(None);
    };
    let (b, t, u) = (st.wind.beta(), st.wind.theta(), st.wind.u());
    let mut p = Vec::new();
    let mut e = Vec::new();
    // Mean (eqs 118–119, 127; with eqs 205, 210).
    let um = s.wind.t_ls_gw() * Vector3::new(u, 0.0, 0.0);
    let (pm, em) = projection_lists(&um)?;
    p.extend(pm);
    e.extend(em.clone());
    let ty205 = theta_yz_printed(b, t).unwrap_or(f64::NAN);
    p.extend([
        ty205.sin(),
        ty205.cos(),
        u_yz_ratio_printed(b, t) * u,
        normal_plane::side(b),
    ]);
    e.extend(em);
    // Instantaneous (eqs 120–121) and relative (eqs 122–123).
    let a = finite_turbulence(s);
    let ui = kinematics::wind_ls(&st, &a);
    let (pi, ei) = projection_lists(&ui)?;
    let (ur, _) = relative_wind_rotated(&st, &finite_motion(s, 1.0));
    let (pr, er) = projection_lists(&ur)?;
    p.extend(pi.into_iter().chain(pr));
    e.extend(ei.into_iter().chain(er));
    Ok(measured(&p, &e))
}

/// Eq. 124's axes from a wind: D = (U_y y + U_z z)/U_yz, A = −S x, L = D × A.
fn axes_eq124(u: &Vector3<f64>) -> [Vector3<f64>; 3] {
    let uyz = (u[1] * u[1] + u[2] * u[2]).sqrt();
    let s = u[1].signum();
    let d = Vector3::new(0.0, u[1], u[2]) / uyz;
    let a = Vector3::new(-s, 0.0, 0.0);
    [d, a, d.cross(&a)]
}

fn check_frames(s: &Sample) -> Result<Option<Measured>> {
    let Some(st) = outside(s)? else {
        return Ok(None);
    };
    let u = st.wind.u();
    let winds = [
        st.wind.t_ls_gw() * Vector3::new(u, 0.0, 0.0),
        kinematics::wind_ls(&st, &finite_turbulence(s)),
        relative_wind_rotated(&st, &finite_motion(s, 1.0)).0,
    ];
    let mut p = Vec::new();
    let mut e = Vec::new();
    for w in winds {
        let pr = project(&w)?;
        let t = t_ls_lnw(pr.theta_yz, pr.side);
        let tp = normal_plane::t_ls_lnw_product(pr.theta_yz, pr.side);
        let ax = axes_eq124(&w);
        for (k, x) in ax.iter().enumerate() {
            p.extend(t.column(k).iter().chain(tp.column(k).iter()));
            e.extend(x.iter().chain(x.iter()));
        }
        p.push(t.determinant());
        e.push(1.0);
    }
    Ok(measured(&p, &e))
}

fn check_t_lnw_gw(s: &Sample) -> Result<Option<Measured>> {
    let Some(st) = outside(s)? else {
        return Ok(None);
    };
    let (b, t) = (st.wind.beta(), st.wind.theta());
    let cf = t_lnw_gw(b, t)?;
    let pr = normal_plane::t_lnw_gw_product(b, t)?;
    // a_D, a_A, a_L as the projections of a on the Lnw axes in Gw.
    let a = finite_turbulence(s);
    let ax = axes_eq124(&(st.wind.t_ls_gw() * Vector3::new(st.wind.u(), 0.0, 0.0)));
    let gw = st.wind.t_gw_ls();
    let proj: Vec<f64> = ax.iter().map(|x| (gw * x).dot(&a)).collect();
    let mut p: Vec<f64> = cf.iter().copied().collect();
    p.extend((cf * a).iter());
    let mut e: Vec<f64> = pr.iter().copied().collect();
    e.extend(proj);
    Ok(measured(&p, &e))
}

/// `s` with the model replaced by its eq. 211 image.
fn eq211<'a>(s: &Setting, m: &'a Eq211Mapped<'a>) -> Setting<'a> {
    Setting {
        wind: s.wind,
        section: s.section,
        model: m,
    }
}

fn check_f_eq132_134(s: &Sample) -> Result<Option<Measured>> {
    let Some(st) = outside(s)? else {
        return Ok(None);
    };
    let mapped = Eq211Mapped::new(st.model);
    let s3 = eq211(&st, &mapped);
    let a = finite_turbulence(s);
    let t = block6(&t_gw_lnw(&st)?);
    let mean = t * mean_force_lnw(&st)?;
    let f132 = t * force_lnw_eq133(&st, &a)? - mean;
    let fls = force_gw_ls_form(&st, &Motion::turbulence(a))? - mean;
    let mean3 = kinematics::mean_force_gw(&s3)?;
    let f3 = kinematics::aero_force_gw_eq73(&s3, &a)? - mean3;
    let p: Vec<f64> = f132
        .iter()
        .chain(fls.iter())
        .chain(mean.iter())
        .copied()
        .collect();
    let e: Vec<f64> = f3
        .iter()
        .chain(f3.iter())
        .chain(mean3.iter())
        .copied()
        .collect();
    Ok(measured(&p, &e))
}

fn check_f_eq143_144(s: &Sample) -> Result<Option<Measured>> {
    let Some(st) = outside(s)? else {
        return Ok(None);
    };
    let mapped = Eq211Mapped::new(st.model);
    let s3 = eq211(&st, &mapped);
    let m = finite_motion(s, 1.0);
    let f132 = force_gw_eq132(&st, &m)?;
    let f = COSTA2D.force(&st, &m)?;
    let f3 = kinematics::motion_force_gw(&s3, &m)?;
    let p: Vec<f64> = f132.iter().chain(f.iter()).copied().collect();
    let e: Vec<f64> = f3.iter().chain(f3.iter()).copied().collect();
    Ok(measured(&p, &e))
}

fn turbulence_only(m: &Motion<D6>) -> Motion<D6> {
    Motion::turbulence(m.a)
}

fn check_u2_eq135(s: &Sample) -> Result<Option<Measured>> {
    let Some(st) = outside(s)? else {
        return Ok(None);
    };
    let p0 = mean_plane(&st)?;
    let p = at_rest::scalar(|m| Ok(u2_eq135(&p0, &turbulence_only(m).a)))?;
    let e = at_rest::scalar(|m| Ok(turbulence_plane(&st, &p0, &turbulence_only(m).a)?.0))?;
    Ok(measured(&p, &e))
}

fn check_theta_eq136(s: &Sample) -> Result<Option<Measured>> {
    let Some(st) = outside(s)? else {
        return Ok(None);
    };
    let p0 = mean_plane(&st)?;
    let p = at_rest::scalar(|m| Ok(theta_eq136(&p0, &turbulence_only(m).a)))?;
    let e = at_rest::scalar(|m| Ok(turbulence_plane(&st, &p0, &turbulence_only(m).a)?.1))?;
    Ok(measured(&p, &e))
}

fn check_t_eq137(s: &Sample) -> Result<Option<Measured>> {
    let Some(st) = outside(s)? else {
        return Ok(None);
    };
    let p0 = mean_plane(&st)?;
    let p = at_rest::matrix3(|m| Ok(t_eq137(&p0, &turbulence_only(m).a)))?;
    let e = at_rest::matrix3(|m| Ok(turbulence_plane(&st, &p0, &turbulence_only(m).a)?.2))?;
    Ok(measured(&p, &e))
}

fn check_c_eq138(s: &Sample) -> Result<Option<Measured>> {
    let Some(st) = outside(s)? else {
        return Ok(None);
    };
    let p0 = mean_plane(&st)?;
    let p = value_and_jacobians::<6>(|m| Ok(c_eq138(&p0, &turbulence_only(m).a)))?;
    let e = value_and_jacobians::<6>(|m| {
        c_lnw(&st, turbulence_plane(&st, &p0, &turbulence_only(m).a)?.1)
    })?;
    Ok(measured(&p, &e))
}

/// The formulation's AD linearisation at the setting (the sample's cached one when the
/// setting is the sample's; H differs, so it is computed here).
fn lin(st: &Setting) -> Result<crate::formulation::Linearisation> {
    COSTA2D.linearise(st)
}

fn check_a_b_eq141(s: &Sample) -> Result<Option<Measured>> {
    let Some(st) = outside(s)? else {
        return Ok(None);
    };
    let p0 = mean_plane(&st)?;
    let ab = block6(&p0.t_lnw_gw) * lin(&st)?.a_b;
    let lit = a_b_lnw_gw_eq141(&st, &p0, true);
    let cor = a_b_lnw_gw_eq141(&st, &p0, false);
    Ok(clarified(lit.as_slice(), cor.as_slice(), ab.as_slice()))
}

fn check_a_b_eq142(s: &Sample) -> Result<Option<Measured>> {
    let Some(st) = outside(s)? else {
        return Ok(None);
    };
    let p0 = mean_plane(&st)?;
    let ab = block6(&st.wind.t_ls_gw()) * lin(&st)?.a_b;
    Ok(measured(
        a_b_ls_gw_eq142(&st, &p0).as_slice(),
        ab.as_slice(),
    ))
}

fn check_relative_eq145(s: &Sample) -> Result<Option<Measured>> {
    let Some(st) = outside(s)? else {
        return Ok(None);
    };
    let p0 = mean_plane(&st)?;
    let p = value_and_jacobians::<3>(|m| Ok(lnw_inputs(&p0, m).0))?;
    let e = value_and_jacobians::<3>(|m| {
        let w = kinematics::relative_wind_gw(&st, m)
            - Vector3::new(c::<D6>(st.wind.u()), c(0.0), c(0.0));
        Ok(apply(&p0.t_lnw_gw, &w))
    })?;
    Ok(measured(&p, &e))
}

fn check_u2_eq148(s: &Sample) -> Result<Option<Measured>> {
    let Some(st) = outside(s)? else {
        return Ok(None);
    };
    let p0 = mean_plane(&st)?;
    let lit = at_rest::scalar(|m| Ok(u2_eq148(&st, &p0, m, Reading::Ls)))?;
    let cor = at_rest::scalar(|m| Ok(u2_eq148(&st, &p0, m, Reading::Lnw)))?;
    let e = at_rest::scalar(|m| Ok(motion_plane(&st, &p0, m)?.0))?;
    Ok(clarified(&lit, &cor, &e))
}

fn check_theta_eq149(s: &Sample) -> Result<Option<Measured>> {
    let Some(st) = outside(s)? else {
        return Ok(None);
    };
    let p0 = mean_plane(&st)?;
    let lit = at_rest::scalar(|m| Ok(theta_eq149(&st, &p0, m, Reading::Ls)))?;
    let cor = at_rest::scalar(|m| Ok(theta_eq149(&st, &p0, m, Reading::Lnw)))?;
    let e = at_rest::scalar(|m| Ok(motion_plane(&st, &p0, m)?.1))?;
    Ok(clarified(&lit, &cor, &e))
}

fn check_t_eq150(s: &Sample) -> Result<Option<Measured>> {
    let Some(st) = outside(s)? else {
        return Ok(None);
    };
    let p0 = mean_plane(&st)?;
    let lit = at_rest::matrix3(|m| Ok(t_eq150(&st, &p0, m, Reading::Ls)))?;
    let cor = at_rest::matrix3(|m| Ok(t_eq150(&st, &p0, m, Reading::Lnw)))?;
    let e = at_rest::matrix3(|m| Ok(motion_plane(&st, &p0, m)?.2))?;
    Ok(clarified(&lit, &cor, &e))
}

fn check_c_eq151(s: &Sample) -> Result<Option<Measured>> {
    let Some(st) = outside(s)? else {
        return Ok(None);
    };
    let p0 = mean_plane(&st)?;
    let p = value_and_jacobians::<6>(|m| Ok(c_eq151(&st, &p0, m)))?;
    let e = value_and_jacobians::<6>(|m| c_lnw(&st, motion_plane(&st, &p0, m)?.1))?;
    Ok(measured(&p, &e))
}

fn check_a_delta_eq154(s: &Sample) -> Result<Option<Measured>> {
    let Some(st) = outside(s)? else {
        return Ok(None);
    };
    let p0 = mean_plane(&st)?;
    let ad = lin(&st)?.a_delta;
    let lit = a_delta_gw_eq154(&st, &p0, Reading::Ls);
    let cor = a_delta_gw_eq154(&st, &p0, Reading::Lnw);
    Ok(clarified(lit.as_slice(), cor.as_slice(), ad.as_slice()))
}

fn check_a_deltadot_eq156(s: &Sample) -> Result<Option<Measured>> {
    let Some(st) = outside(s)? else {
        return Ok(None);
    };
    let (_, _, add) = printed_gw_2d(&st)?;
    Ok(measured(add.as_slice(), lin(&st)?.a_deltadot.as_slice()))
}

fn check_eq156_claim(s: &Sample) -> Result<Option<Measured>> {
    let Some(st) = outside(s)? else {
        return Ok(None);
    };
    let l = lin(&st)?;
    let mut claim = Matrix6::<f64>::zeros();
    claim.fixed_view_mut::<6, 3>(0, 0).copy_from(&(-l.a_b));
    Ok(measured(claim.as_slice(), l.a_deltadot.as_slice()))
}

fn check_second_order(s: &Sample) -> Result<Option<Measured>> {
    let Some(st) = outside(s)? else {
        return Ok(None);
    };
    let m = finite_motion(s, 1.0);
    let (ab, ad, add) = printed_gw_2d(&st)?;
    let jp_m = ab * m.a + ad * m.delta + add * m.delta_dot;
    let (e, _) = second_order::remainder_error(&COSTA2D, &st, &m, &jp_m)?;
    Ok(Some(Measured::printed(e)))
}

/// The plane state $`(F, J)`$ at a band edge $`U_y = \sigma\delta U`$ (σ = ±1), $`U_z = U\sin\theta`$, read
/// from the thesis' printed forms at the mean wind that has it: β_e = 0 or 180°,
/// $`\theta_e = \operatorname{atan2}(\sin\theta, \delta)`$, $`U_e = U\sqrt{\delta^2 + \sin^2\theta}`$ (eqs 134,
/// 140–142; J from $`A_{b,LsLs}`$ rows y, z, rx and columns y, z; F from eq. 134 in Ls).
pub fn edge_state_printed(
    s: &Setting,
    sigma: f64,
    delta: f64,
) -> Result<(Vector3<f64>, Matrix3x2<f64>)> {
    let (t, u) = (s.wind.theta(), s.wind.u());
    let th_e = t.sin().atan2(delta);
    let u_e = u * (delta * delta + t.sin().powi(2)).sqrt();
    let b_e = if sigma > 0.0 { 0.0 } else { PI };
    let se = Setting {
        wind: MeanWind::new(b_e, th_e, u_e)?,
        ..*s
    };
    let p = mean_plane(&se)?;
    let ab_ls = a_b_ls_gw_eq142(&se, &p) * t_gw_ls(b_e, th_e);
    let f_ls = block6(&p.t_ls_lnw) * mean_force_lnw(&se)?;
    let j = Matrix3x2::new(
        ab_ls[(1, 1)],
        ab_ls[(1, 2)],
        ab_ls[(2, 1)],
        ab_ls[(2, 2)],
        ab_ls[(3, 1)],
        ab_ls[(3, 2)],
    );
    Ok((Vector3::new(f_ls[1], f_ls[2], f_ls[3]), j))
}

/// The Ls closed form of a 2D linearisation (`derivations/costa2d.md`, "An equivalent
/// closed form in Ls") from a plane state (F, J) and the element's mean wind, in Gw:
/// $`A_{b,Ls}`$ rows y, z, rx = $`[0\ J]`$; $`A_{\Delta,Ls}`$ rotation columns $`J\,\delta(U_y, U_z)`$ with
/// $`\delta U_y = r_xU_z - r_zU_x`$, $`\delta U_z = r_yU_x - r_xU_y`$, plus $`r\times F`$, $`r\times M`$;
/// $`A_{\dot\Delta,Ls} = [-A_{b,Ls}\ 0]`$; and the mean force $`(0, F_y, F_z, M_x, 0, 0)`$.
pub fn assemble_ls_closed_form(
    s: &Setting,
    f: &Vector3<f64>,
    j: &Matrix3x2<f64>,
) -> crate::formulation::Linearisation {
    let u = s.wind.t_ls_gw() * Vector3::new(s.wind.u(), 0.0, 0.0);
    let (ux, uy, uz) = (u[0], u[1], u[2]);
    let mut ab = Matrix6x3::<f64>::zeros();
    let mut ad = Matrix6::<f64>::zeros();
    for r in 0..3 {
        ab[(1 + r, 1)] = j[(r, 0)];
        ab[(1 + r, 2)] = j[(r, 1)];
        ad[(1 + r, 3)] = j[(r, 0)] * uz - j[(r, 1)] * uy;
        ad[(1 + r, 4)] = j[(r, 1)] * ux;
        ad[(1 + r, 5)] = -j[(r, 0)] * ux;
    }
    let (fy, fz, mx) = (f[0], f[1], f[2]);
    ad[(0, 4)] += fz;
    ad[(0, 5)] -= fy;
    ad[(1, 3)] -= fz;
    ad[(2, 3)] += fy;
    ad[(4, 5)] += mx;
    ad[(5, 4)] -= mx;
    let mut add = Matrix6::<f64>::zeros();
    add.fixed_view_mut::<6, 3>(0, 0).copy_from(&(-ab));
    let (g, l) = (block6(&s.wind.t_gw_ls()), s.wind.t_ls_gw());
    let l6 = block6(&l);
    crate::formulation::Linearisation {
        f0: g * Vector6::new(0.0, fy, fz, mx, 0.0, 0.0),
        a_b: g * ab * l,
        a_delta: g * ad * l6,
        a_deltadot: g * add * l6,
    }
}

fn check_band_rule(s: &Sample) -> Result<Option<Measured>> {
    if !band::in_band(&s.wind) {
        return Ok(None);
    }
    let st = with_h(s)?;
    let delta = band::BAND_DELTA;
    let (fp, jp) = edge_state_printed(&st, 1.0, delta)?;
    let (fm, jm) = edge_state_printed(&st, -1.0, delta)?;
    let uy = st.wind.u() * st.wind.theta().cos() * st.wind.beta().cos();
    let w = 0.5 * (1.0 + uy / (delta * st.wind.u()));
    let want = assemble_ls_closed_form(&st, &(fp * w + fm * (1.0 - w)), &(jp * w + jm * (1.0 - w)));
    let got = lin(&st)?;
    Ok(
        measured(got.stacked().as_slice(), want.stacked().as_slice()).map(|m| {
            Measured::printed(max_err([
                m.printed,
                rel_err(got.f0.as_slice(), want.f0.as_slice()),
            ]))
        }),
    )
}

static ERR_141: Erratum = Erratum {
    id: "costa2023-eq141-agw",
    kind: ErratumKind::Clarification,
    extraction: crate::check::Extraction::NotAMark(crate::check::A_READING),
    source: "costa2023",
    equation: "141",
    entry: "middle member: the vector the chain T_LnwLs T_GwLsᵀ acts on",
    printed: "A_b,Lnw T_LnwLs T_GwLsᵀ a_Lnw (the last vector's subscript is a three-letter L run, `𝒂𝒂𝑳𝑳𝑳𝑳𝑳𝑳`)",
    derived: "A_b,Lnw T_LnwLs T_LsGw a_Gw = A_b,LnwGw a_Gw: the chain T_LnwLs T_LsGw maps Gw components to Lnw and only acts on a_Gw, as the last member A_b,LnwGw a_Gw says",
    evidence: "read literally the middle member applies T_LnwGw twice (a_Gw ↦ A_b,Lnw T_LnwGw T_LnwGw a_Gw), which fails against the AD Jacobian of the non-linear 2D force wherever T_LnwGw ≠ I (β ≠ 0°, 180°); with a_Gw it is exact. A typographical slip with no effect on the last member",
};

static ERR_148: Erratum = Erratum {
    id: "costa2023-eq148-readings",
    kind: ErratumKind::Clarification,
    extraction: crate::check::Extraction::NotAMark(crate::check::A_READING),
    source: "costa2023",
    equation: "148",
    entry: "the rotation in the bracket, `2𝑆𝑆𝑆𝑆𝛥𝛥𝑟𝑟𝑟𝑟`",
    printed: "2SS Δ_r? sin β cos θ (glyphs doubled, the rotation's subscript and the factor after S collapsed)",
    derived: "2SU Δ_rL sin β cos θ: \"SS\" is S·U (the bracket is a velocity) and Δ_r? is the Lnw rotation Δ_rL about the lift axis (eq 152's Δ_Lnw)",
    evidence: "exact against the Jacobian of the exact U~~_yz² with the Lnw reading; the Ls reading Δ_rz agrees only at θ = 0 with S = +1 and fails elsewhere (this check's printed column)",
};

static ERR_149: Erratum = Erratum {
    id: "costa2023-eq149-readings",
    kind: ErratumKind::Clarification,
    extraction: crate::check::Extraction::NotAMark(crate::check::A_READING),
    source: "costa2023",
    equation: "149",
    entry: "the rotation in the numerator, `𝑆𝑆𝑆𝑆𝛥𝛥𝑟𝑟𝑟𝑟`",
    printed: "SS Δ_r? sin β cos θ",
    derived: "SU Δ_rD sin β cos θ: \"SS\" is S·U (the numerator is a velocity), Δ_r? the Lnw rotation Δ_rD about the drag axis",
    evidence: "exact against the Jacobian of the exact θ~~_yz (atan2 of the relative wind in the rotated element) with the Lnw reading; the Ls reading Δ_ry fails except at θ = 0, S = +1",
};

static ERR_150: Erratum = Erratum {
    id: "costa2023-eq150-readings",
    kind: ErratumKind::Clarification,
    extraction: crate::check::Extraction::NotAMark(crate::check::A_READING),
    source: "costa2023",
    equation: "150",
    entry: "the four `𝛥𝛥𝑟𝑟𝑟𝑟` entries (1,2), (2,1), (2,3), (3,2)",
    printed: "Δ_r? (collapsed subscripts)",
    derived: "−Δ_rL at (1,2), Δ_rL at (2,1), −Δ_rD at (2,3), Δ_rD at (3,2): the first-order rotation [r_Lnw]× of the Lnw axes",
    evidence: "exact against the Jacobian of the exact T_LnwLnw≈ = T_LnwLs T_LsLs≈ T_Ls≈Lnw≈ with the Lnw reading (including the text's claim that it does not depend on Δ_M); the Ls reading (Δ_rz, Δ_ry) fails except at θ = 0, S = +1",
};

static ERR_154: Erratum = Erratum {
    id: "costa2023-eq154-readings",
    kind: ErratumKind::Clarification,
    extraction: crate::check::Extraction::NotAMark(crate::check::A_READING),
    source: "costa2023",
    equation: "154",
    entry: "the column labels `𝑨𝑨𝜟𝜟𝒓𝒓𝒓𝒓 𝑨𝑨𝜟𝜟𝑴𝑴 𝑨𝑨𝜟𝜟𝒓𝒓𝒓𝒓` (eq 153) and the (1,3), (3,3) factors `2𝑆𝑆𝑆𝑆𝐶𝐶𝐷𝐷`, `2𝑆𝑆𝑆𝑆𝐶𝐶𝐿𝐿`",
    printed: "columns A_Δr?, A_ΔM, A_Δr?; 2SS C_D, 2SS C_L",
    derived: "columns A_ΔrD, A_ΔM, A_ΔrL (the order of Δ_Lnw in eq 152); 2S H C_D and 2S B C_L (a length is needed: compare the (5,3) entry 2SB²C_M, printed in full; \"2SU\" would be dimensionally wrong)",
    evidence: "eq 154 with the Lnw columns is exact against the AD Jacobian of the non-linear 2D force w.r.t. Δ_Gw (every entry); the columns read as the Ls rotations (Δ_ry, Δ_M, Δ_rz) fail except at θ = 0, S = +1",
};

/// The costa2d checks.
pub static CHECKS: &[Check] = &[
    Check {
        id: "costa2d.projection_eq118_123",
        source: "costa2023",
        audits: &["118", "119", "120", "121", "122", "123", "127"],
        uses: &["53", "66", "205", "210"],
        compares: "U_yz, θ_yz = arcsin(U_z/U_yz) and S = sgn cos β of the mean, instantaneous (20 % turbulence) and relative (finite motion) winds (eqs 118–123, 127; the mean also by eqs 205, 210) vs the geometric projection (U_yz, atan2(U_z, |U_y|), sgn U_y); sin and cos of θ_yz compared (outside the band)",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["frames::normal_plane::theta_yz_arcsin", "frames::normal_plane::project"],
        run: Run::MeanWind(check_projection),
    },
    Check {
        id: "costa2d.frames_eq124_130",
        source: "costa2023",
        audits: &["124", "125", "126", "128", "129", "130"],
        uses: &["127"],
        compares: "the columns of T_LsLnw (eqs 128–130, explicit and as (R_Y(θ_yz)R_Z(−Sπ/2))ᵀ) of the mean, instantaneous and relative winds vs the axes of eqs 124–126: D = (U_y y + U_z z)/U_yz, A = −Sx, L = D × A; det = +1",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["frames::normal_plane::t_ls_lnw", "frames::normal_plane::t_ls_lnw_product"],
        run: Run::MeanWind(check_frames),
    },
    Check {
        id: "costa2d.T_LnwGw_eq131",
        source: "costa2023",
        audits: &["131"],
        uses: &["128"],
        compares: "T_LnwGw in closed form vs T_LsLnwᵀ T_LsGw; a_Lnw = T_LnwGw a vs the projections of a on D, A, L (20 % turbulence)",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["frames::normal_plane::t_lnw_gw", "frames::normal_plane::t_lnw_gw_product"],
        run: Run::MeanWind(check_t_lnw_gw),
    },
    Check {
        id: "costa2d.f_eq132_134",
        source: "costa2023",
        audits: &["132", "133", "134"],
        uses: &["73", "78", "207", "211", "213"],
        compares: "the non-linear 2D buffeting force at 20 % turbulence by eqs 132–134 (Lnw~ construction) and by its Ls form, and the mean force (eq 134), vs the 3D force (eqs 73, 78) fed with the eq 211 + 213 image of the model's β = 0 curves (relation (a)); random H",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::costa2d::force_lnw_eq133", "formulation::costa2d::force_gw_ls_form", "formulation::costa2d::mean_force_lnw"],
        run: Run::MeanWind(check_f_eq132_134),
    },
    Check {
        id: "costa2d.f_eq143_144",
        source: "costa2023",
        audits: &["143", "144"],
        uses: &["91", "132", "211", "213"],
        compares: "the non-linear 2D force at a finite motion (10 % turbulence and velocity, 0.05 rad) by eqs 143–144 and 132 (Lnw≈ construction) and the formulation's force vs the 3D force (eqs 61–72, 91–93) with the eq 211 + 213 coefficients",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::costa2d::force_lnw_eq143", "formulation::costa2d::force_gw_eq132"],
        run: Run::MeanWind(check_f_eq143_144),
    },
    Check {
        id: "costa2d.U2_eq135",
        source: "costa2023",
        audits: &["135"],
        uses: &["120", "131"],
        compares: "U~_yz² ≈ U_yz² + 2U_yz a_D (eq 135) vs the exact U~_yz² of the instantaneous wind: value and Jacobians",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::costa2d::u2_eq135", "formulation::costa2d::turbulence_plane"],
        run: Run::MeanWind(check_u2_eq135),
    },
    Check {
        id: "costa2d.theta_eq136",
        source: "costa2023",
        audits: &["136"],
        uses: &["121", "131"],
        compares: "θ~_yz ≈ θ_yz + a_L/U_yz (eq 136) vs the exact θ~_yz: value and Jacobians",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::costa2d::theta_eq136"],
        run: Run::MeanWind(check_theta_eq136),
    },
    Check {
        id: "costa2d.T_eq137",
        source: "costa2023",
        audits: &["137"],
        uses: &["129"],
        compares: "eq 137 vs the exact T_LnwLnw~ = T_LnwLs T_LsLnw~ (S~ at the instant): value and Jacobians",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::costa2d::t_eq137"],
        run: Run::MeanWind(check_t_eq137),
    },
    Check {
        id: "costa2d.C_eq138",
        source: "costa2023",
        audits: &["138"],
        uses: &["4", "136"],
        compares: "C_Lnw(θ~_yz) (eq 4 on the β = 0 curves, H-normalised drag) vs C_Lnw + C'_Lnw Δθ~_yz (eq 138): value and Jacobians",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::costa2d::c_eq138", "formulation::costa2d::c_lnw"],
        run: Run::MeanWind(check_c_eq138),
    },
    Check {
        id: "costa2d.A_b_eq139_141",
        source: "costa2023",
        audits: &["139", "140", "141"],
        uses: &["133", "134"],
        compares: "AD Jacobian of the non-linear 2D force w.r.t. a_Gw, rows in Lnw, vs A_b,Lnw T_LnwGw (eqs 140–141, χ = 1; corrected) and vs eq 141's middle member applied to a_Lnw as printed (printed); random H",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: Some(&ERR_141),
        code: &["formulation::costa2d::a_b_lnw_eq140", "formulation::costa2d::a_b_lnw_gw_eq141"],
        run: Run::MeanWind(check_a_b_eq141),
    },
    Check {
        id: "costa2d.A_b_Ls_eq142",
        source: "costa2023",
        audits: &["142"],
        uses: &["141"],
        compares: "T_LsLnw A_b,LnwGw (eq 142) vs the AD Jacobian with the rows in Ls",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::costa2d::a_b_ls_gw_eq142"],
        run: Run::MeanWind(check_a_b_eq142),
    },
    Check {
        id: "costa2d.relative_eq145_147",
        source: "costa2023",
        audits: &["145", "146", "147"],
        uses: &["61", "62", "63", "131"],
        compares: "a~~_Lnw = a_Lnw − Δ̇_Lnw (eqs 145–147) vs the Lnw components of the 3D relative turbulence (eqs 61–63): value and Jacobians",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::costa2d::lnw_inputs"],
        run: Run::MeanWind(check_relative_eq145),
    },
    Check {
        id: "costa2d.U2_eq148",
        source: "costa2023",
        audits: &["148"],
        uses: &["122", "145"],
        compares: "eq 148 with Δ_rL and SU (corrected) and with the Ls rotation Δ_rz (printed) vs the exact U~~_yz² of the relative wind in the rotated element: value and Jacobians",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: Some(&ERR_148),
        code: &["formulation::costa2d::u2_eq148", "formulation::costa2d::motion_plane"],
        run: Run::MeanWind(check_u2_eq148),
    },
    Check {
        id: "costa2d.theta_eq149",
        source: "costa2023",
        audits: &["149"],
        uses: &["123", "147"],
        compares: "eq 149 with Δ_rD and SU (corrected) and with the Ls rotation Δ_ry (printed) vs the exact θ~~_yz: value and Jacobians",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: Some(&ERR_149),
        code: &["formulation::costa2d::theta_eq149"],
        run: Run::MeanWind(check_theta_eq149),
    },
    Check {
        id: "costa2d.T_eq150",
        source: "costa2023",
        audits: &["150"],
        uses: &["130", "144", "149"],
        compares: "eq 150 with (Δ_rL, Δ_rD) (corrected) and with (Δ_rz, Δ_ry) (printed) vs the exact T_LnwLnw≈ (eq 144): value and Jacobians (the Δ_M column is 0, the text's claim)",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: Some(&ERR_150),
        code: &["formulation::costa2d::t_eq150"],
        run: Run::MeanWind(check_t_eq150),
    },
    Check {
        id: "costa2d.C_eq151",
        source: "costa2023",
        audits: &["151"],
        uses: &["4", "149"],
        compares: "C_Lnw(θ~~_yz) vs C_Lnw + C'_Lnw Δθ~~_yz (eq 151, with eq 149): value and Jacobians",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::costa2d::c_eq151"],
        run: Run::MeanWind(check_c_eq151),
    },
    Check {
        id: "costa2d.A_delta_eq152_154",
        source: "costa2023",
        audits: &["152", "153", "154"],
        uses: &["143"],
        compares: "AD Jacobian of the non-linear 2D force w.r.t. Δ_Gw vs eqs 153–154 in Gw with the columns Δ_rD, Δ_M, Δ_rL and 2SHC_D, 2SBC_L (corrected) and with the columns read as Ls rotations (printed); random H",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: Some(&ERR_154),
        code: &["formulation::costa2d::a_delta_lnw_eq154", "formulation::costa2d::a_delta_gw_eq154"],
        run: Run::MeanWind(check_a_delta_eq154),
    },
    Check {
        id: "costa2d.A_deltadot_eq155_156",
        source: "costa2023",
        audits: &["155", "156"],
        uses: &["140", "143"],
        compares: "AD Jacobian w.r.t. Δ̇_Gw vs eqs 155–156 (−A_b,Lnw, χ = 1) in Gw",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::costa2d::a_deltadot_lnw_eq156"],
        run: Run::MeanWind(check_a_deltadot_eq156),
    },
    Check {
        id: "costa2d.eq156_claim",
        source: "costa2023",
        audits: &["156"],
        uses: &["143", "145", "146", "147"],
        compares: "the claim of eq 156, AD against AD: the Δ̇ Jacobian equals −(the a Jacobian) in its translational columns and is 0 in its rotational ones",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::costa2d::force_gw_ls_form"],
        run: Run::MeanWind(check_eq156_claim),
    },
    Check {
        id: "costa2d.second_order",
        source: "costa2023",
        audits: &[],
        uses: &["141", "152", "154", "156"],
        compares: "remainder (f~~(εm) − f~~(0) − ε(eqs 141, 154, 156)m − ε³/6 D³f)/ε² vs ½ mᵀHm (AD, third-order dual) along a finite (a, Δ, Δ̇), ε for a 1e-3 rad flow-angle step (outside the band)",
        measure: Measure::Relative,
        tolerance: second_order::TOLERANCE,
        erratum: None,
        code: &["formulation::second_order::remainder_error", "formulation::costa2d::printed_gw_2d"],
        run: Run::MeanWind(check_second_order),
    },
    Check {
        id: "costa2d.band_rule",
        source: "costa2023",
        audits: &[],
        uses: &["134", "140", "142", "154", "156"],
        compares: "inside the band: the formulation's AD linearisation and mean force vs the band rule rebuilt from the thesis' printed forms at the band edges U_y = ±δU (eqs 134, 142 at β = 0°/180°, θ_e = atan2(sin θ, δ)), interpolated in U_y and assembled by the Ls closed form",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::costa2d::band::band_state", "formulation::costa2d::checks::assemble_ls_closed_form"],
        run: Run::MeanWind(check_band_rule),
    },
];
