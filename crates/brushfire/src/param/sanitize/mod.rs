//! Sanitization (paper Sec. 6): make a nearly seamless parametrization
//! exactly seamless and exactly boundary-aligned, keeping its rotations,
//! its singularities and its alignment, moving parameters as little as
//! possible.
//!
//! Around each vertex the cut facets (those whose transition is not the
//! identity) split the tet corners into sectors that share one parameter
//! value. The unknowns are the sectors' values, one translation per cut
//! sheet and one aligned value per boundary sheet. Every cut facet relates
//! the sectors on its two sides (`u⁺ = R u⁻ + T`), every boundary facet
//! fixes one component of its sectors. The sector unknowns are eliminated
//! with a union-find of signed offsets ([`forms::Classes`]); what remains is
//! the small core system over the sheets' unknowns (cycle conditions at
//! branches, fixpoints at singular edges), solved exactly in row echelon
//! form by back substitution. Free unknowns take the input's values rounded
//! to a dyadic grid, implied ones follow exactly, and each sector's value is
//! the input's, rounded, wherever the constraints leave it free.

mod forms;
mod structure;

use std::time::Instant;

use crate::error::{InputError, InputErrorKind, Location};
use crate::exact::Rational;
use crate::io::hexex::RawParamMesh;
use forms::{Classes, Form};
use structure::Structure;

/// What sanitizing a parametrization did.
#[derive(Clone, Debug, PartialEq)]
pub struct SanitizeReport {
    /// The largest change of any parameter (in the input's units).
    pub max_change: f64,
    /// Cut sheets (regions of cut facets with one transition).
    pub cut_sheets: usize,
    /// Boundary sheets (regions of boundary facets with one aligned value).
    pub align_sheets: usize,
    /// Independent constraints of the core system.
    pub core_rank: usize,
    /// Seconds taken.
    pub seconds: f64,
}

/// Values are rounded to multiples of `2^-GRID_BITS` times a power of two
/// near the parametrization's size: exact doubles with room to spare.
const GRID_BITS: i32 = 36;

/// Round `x` to the grid `2^-bits`.
fn quantize(x: f64, bits: i32) -> Rational {
    let scaled = (x * 2f64.powi(bits)).round();
    let den = 1i64 << bits;
    Rational::new(scaled as i64, den).expect("nonzero denominator")
}

/// Sanitize `raw`: every decision is made on the input's values with a
/// tolerance relative to its size, every output value is exact. Returns the
/// exactly seamless parametrization (same mesh, new parameters).
pub(crate) fn sanitize(raw: &RawParamMesh) -> Result<(RawParamMesh, SanitizeReport), InputError> {
    let start = Instant::now();
    let s = Structure::analyze(raw)?;
    let bits = (GRID_BITS - s.scale.log2().ceil() as i32).clamp(8, 52);
    // Scalar unknowns: three per sector. Global unknowns: three per cut
    // sheet, one per align sheet.
    let mut classes = Classes::new(3 * s.sector_count);
    for f in &s.cut_facets {
        let sheet = &s.cut_sheets[f.sheet];
        for (x_from, x_to) in f.corners {
            let (a, b) = (s.sector[x_to], s.sector[x_from]);
            for i in 0..3 {
                let (j, sign) = sheet.rotation_map[i];
                let t = Form::unknown(3 * f.sheet as u32 + i as u32);
                classes.relate(3 * a + i, sign, 3 * b + j, &t);
            }
        }
    }
    let first_align = 3 * s.cut_sheets.len() as u32;
    for f in &s.boundary_facets {
        let c = Form::unknown(first_align + f.sheet as u32);
        for &x in &f.corners {
            classes.bind(3 * s.sector[x] + f.axis, &c);
        }
    }
    // The sheets' unknowns: free ones at the input's estimates.
    let estimates: Vec<f64> = s
        .cut_sheets
        .iter()
        .flat_map(|sh| sh.translation)
        .chain(s.align_sheets.iter().copied())
        .collect();
    let globals = classes
        .core
        .solve(estimates.len(), &|g| quantize(estimates[g], bits));
    let values = sector_values(&s, &mut classes, &globals, &estimates, bits);
    let mut out = raw.clone();
    let mut max_change = 0f64;
    for (t, corners) in out.params.iter_mut().enumerate() {
        for (k, corner) in corners.iter_mut().enumerate() {
            let sector = s.sector[4 * t + k];
            for (i, x) in corner.iter_mut().enumerate() {
                let new = values[3 * sector + i].clone();
                max_change = max_change.max((new.to_f64() - x.to_f64()).abs());
                *x = new;
            }
        }
    }
    let tolerance = s.tolerance;
    if max_change > 1e3 * tolerance {
        return Err(InputError::new(
            &raw.path,
            Location::File,
            InputErrorKind::TooFarToSanitize {
                change: max_change,
                tolerance,
            },
        ));
    }
    Ok((
        out,
        SanitizeReport {
            max_change,
            cut_sheets: s.cut_sheets.len(),
            align_sheets: s.align_sheets.len(),
            core_rank: classes.core.rank(),
            seconds: start.elapsed().as_secs_f64(),
        },
    ))
}

/// Exact values of every scalar sector unknown: bound roots as their forms
/// give them, free roots at the average their class's estimates imply.
fn sector_values(
    s: &Structure,
    classes: &mut Classes,
    globals: &[Rational],
    estimates: &[f64],
    bits: i32,
) -> Vec<Rational> {
    let n = 3 * s.sector_count;
    let found: Vec<(usize, i8, Form)> = (0..n).map(|x| classes.find(x)).collect();
    let mut sum = vec![0f64; n];
    let mut count = vec![0u32; n];
    for (x, (root, sign, offset)) in found.iter().enumerate() {
        // x = sign · root + offset → root ≈ sign · (estimate − offset)
        let implied = f64::from(*sign) * (s.estimate[x] - offset.eval_f64(estimates));
        sum[*root] += implied;
        count[*root] += 1;
    }
    let roots: Vec<Option<Rational>> = (0..n)
        .map(|r| {
            (count[r] > 0).then(|| match classes.binding(r) {
                Some(form) => form.eval(globals),
                None => quantize(sum[r] / f64::from(count[r]), bits),
            })
        })
        .collect();
    found
        .into_iter()
        .map(|(root, sign, offset)| {
            let r = roots[root].as_ref().expect("a root of its own class");
            let r = if sign > 0 { r.clone() } else { -r };
            &r + &offset.eval(globals)
        })
        .collect()
}
