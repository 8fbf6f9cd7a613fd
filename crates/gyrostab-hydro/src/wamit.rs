//! Readers of WAMIT-format output (WAMIT User Manual, ch. 4 "Output"):
//! `.1` (added mass and radiation damping), `.3` (wave excitation) and
//! `.hst` (hydrostatic stiffness), as WAMIT writes them and as Capytaine's
//! `export_dataset(..., format="wamit")` does, into a
//! [`HydrodynamicDatabase`] of sway and roll.
//!
//! The files are non-dimensional, with the length scale ULEN (`L` below),
//! the water density ρ and gravity g stated by the user (they are not in the
//! files):
//!
//! - `.1`: `PER I J Ā B̄`, with Ā = A/(ρL^k) and B̄ = B/(ρωL^k), k = 3, 4, 5
//!   for translation–translation, mixed and rotation–rotation pairs;
//!   PER = −1 is ω = 0 and PER = 0 is ω = ∞ (those rows carry Ā only);
//! - `.3`: `PER BETA I |X̄| phase Re Im`, X̄ = X/(ρgAL^m), m = 2 for forces,
//!   3 for moments, BETA in degrees; the real and imaginary parts are used,
//!   and the modulus is checked against them;
//! - `.hst`: `I J C̄`, C̄44 = C44/(ρgL⁴).
//!
//! PER is the wave period in seconds (WAMIT's default IPEROUT = 1). Numbers
//! may be separated by spaces or tabs, or run together in fixed-width
//! Fortran columns (`-1.234E+00-5.678E-01`); `D` exponents are accepted.
//! Modes other than sway (2) and roll (4) are read, checked and left out.
//! Every error names the file and the line.
//!
//! ```
//! use gyrostab_hydro::wamit::{self, WamitScaling};
//!
//! // Two periods of a roll-only `.1`, non-dimensional with ULEN = 1.
//! let text = "  -1.0  4  4  0.30\n   0.0  4  4  0.20\n   6.283185307179586  4  4  0.25  0.05\n   3.141592653589793  4  4  0.24  0.08\n";
//! let scaling = WamitScaling { length: 1.0, density: 1025.0, gravity: 9.80665, radiating_mode_first: false };
//! let radiation = wamit::parse_radiation(text, "boat.1", scaling)?;
//! // ω = 1 and 2 rad/s, in increasing order; A = ρ Ā, B = ρ ω B̄.
//! assert_eq!(radiation.frequencies(), &[1.0, 2.0]);
//! assert!((radiation.added_mass()[1][(1, 1)] - 1025.0 * 0.24).abs() < 1e-9);
//! assert!((radiation.damping()[1][(1, 1)] - 1025.0 * 2.0 * 0.08).abs() < 1e-9);
//! assert!((radiation.added_mass_infinite().unwrap()[(1, 1)] - 1025.0 * 0.20).abs() < 1e-9);
//! // A malformed line is refused with its number.
//! let error = wamit::parse_radiation("1.0 4 4 x 0.1\n", "boat.1", scaling).unwrap_err();
//! assert!(error.to_string().contains("boat.1, line 1"));
//! # Ok::<(), gyrostab_hydro::HydroError>(())
//! ```

use std::collections::BTreeMap;
use std::f64::consts::TAU;
use std::path::Path;

use nalgebra::{Complex, Matrix2, Vector2};

use crate::database::{ExcitationCoefficients, HydrodynamicDatabase, RadiationCoefficients};
use crate::error::{HydroError, Result};

/// Largest WAMIT file read, bytes: a database of sway and roll is
/// kilobytes; this bounds what a wrong path can make us read.
pub const MAX_FILE_BYTES: u64 = 64 << 20;

/// Relative disagreement allowed between a `.3` line's modulus and its real
/// and imaginary parts (the columns are written to 6 or 7 digits).
const MODULUS_TOLERANCE: f64 = 1e-4;

/// Characters of a token echoed in a message: a line of junk is not
/// repeated whole.
const MAX_TOKEN_CHARS: usize = 40;

/// The dimensional scales of a WAMIT file set: the length scale ULEN, m,
/// and the density (kg/m³) and gravity (m/s²) of the run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WamitScaling {
    /// ULEN, m.
    pub length: f64,
    /// Water density ρ, kg/m³.
    pub density: f64,
    /// Gravity g, m/s².
    pub gravity: f64,
    /// Whether a `.1` file's `I` is the radiating mode and `J` the
    /// influenced one, the transpose of WAMIT's A_ij (force in mode i due to
    /// motion in mode j). Capytaine 3.0's exporter writes them so; WAMIT
    /// itself does not. Potential-flow coefficients are symmetric, but a
    /// BEM's sway–roll pair differs by its discretisation (2 % for the
    /// built-in boat), so the order matters to a millionth.
    pub radiating_mode_first: bool,
}

impl Default for WamitScaling {
    /// ULEN 1 m, sea water 1025 kg/m³, standard gravity.
    fn default() -> Self {
        Self {
            length: 1.0,
            density: crate::SEA_WATER_DENSITY,
            gravity: crate::STANDARD_GRAVITY,
            radiating_mode_first: false,
        }
    }
}

impl WamitScaling {
    /// Checks the scales, and that every factor the files are multiplied
    /// by (ρL³ to ρL⁵, ρgL² to ρgL⁴) is a normal number: a ULEN whose
    /// powers overflow or underflow would turn every coefficient into
    /// infinity or zero.
    fn check(self) -> Result<Self> {
        crate::error::positive("length", self.length)?;
        crate::error::positive("density", self.density)?;
        crate::error::positive("gravity", self.gravity)?;
        let factors = (3..=5)
            .map(|power| self.density * self.length.powi(power))
            .chain((2..=4).map(|power| self.density * self.gravity * self.length.powi(power)));
        for factor in factors {
            if !factor.is_normal() {
                return Err(HydroError::OutOfRange {
                    field: "length",
                    value: self.length,
                    expected: "a length scale whose powers ρL³…ρL⁵ and ρgL²…ρgL⁴ are \
                               finite and not zero",
                });
            }
        }
        Ok(self)
    }
}

/// A number as a message shows it: in exponent form when it is huge or
/// tiny, so that 1e308 is not written out in 309 digits.
fn shown(value: f64) -> String {
    if value != 0.0 && value.is_finite() && !(1e-6..1e9).contains(&value.abs()) {
        format!("{value:e}")
    } else {
        format!("{value}")
    }
}

/// A token as a message shows it: its first [`MAX_TOKEN_CHARS`]
/// characters.
fn clipped(token: &str) -> String {
    if token.chars().count() > MAX_TOKEN_CHARS {
        token.chars().take(MAX_TOKEN_CHARS).collect::<String>() + "…"
    } else {
        token.to_owned()
    }
}

/// A WAMIT mode number (1–6 rigid body, above 6 generalised) as this
/// database's index: sway 0, roll 1, anything else `None`.
fn database_index(mode: i64) -> Option<usize> {
    match mode {
        2 => Some(crate::database::SWAY),
        4 => Some(crate::database::ROLL),
        _ => None,
    }
}

/// The WAMIT mode number of a database index.
fn wamit_mode(index: usize) -> u8 {
    if index == crate::database::SWAY { 2 } else { 4 }
}

/// Whether a rigid-body mode is a rotation (4, 5, 6).
fn is_rotation(mode: i64) -> bool {
    (4..=6).contains(&mode)
}

/// One file's lines, split into numbers, with the file's name and each
/// line's number for messages.
struct Table<'a> {
    file: &'a str,
}

impl Table<'_> {
    fn error(&self, line: usize, message: impl Into<String>) -> HydroError {
        HydroError::Wamit {
            file: self.file.to_owned(),
            line,
            message: message.into(),
        }
    }

    /// The numbers of each non-empty line: `(line number, numbers)`.
    fn rows<'t>(&self, text: &'t str) -> impl Iterator<Item = Result<(usize, Vec<f64>)>> + 't
    where
        Self: 't,
    {
        let file = self.file.to_owned();
        text.lines().enumerate().filter_map(move |(index, line)| {
            let line_number = index + 1;
            if line.trim().is_empty() {
                return None;
            }
            Some(
                split_numbers(line)
                    .map(|numbers| (line_number, numbers))
                    .map_err(|token| HydroError::Wamit {
                        file: file.clone(),
                        line: line_number,
                        message: format!("`{}` is not a number", clipped(&token)),
                    }),
            )
        })
    }

    /// `value × scale`, the coefficient `what` in SI units, if it is finite.
    fn scaled(&self, line: usize, what: &str, value: f64, scale: f64) -> Result<f64> {
        let product = value * scale;
        if product.is_finite() {
            Ok(product)
        } else {
            Err(self.error(
                line,
                format!(
                    "{what} = {} is not finite in SI units (× {})",
                    shown(value),
                    shown(scale)
                ),
            ))
        }
    }

    /// A database error of the whole file, as the file's error.
    fn whole(&self, error: HydroError) -> HydroError {
        match error {
            HydroError::Database { message } => self.error(0, message),
            other => other,
        }
    }

    /// A mode number from a column that must hold an integer 1–99.
    fn mode(&self, line: usize, value: f64, column: &str) -> Result<i64> {
        if value.fract() == 0.0 && (1.0..=99.0).contains(&value) {
            Ok(value as i64)
        } else {
            Err(self.error(
                line,
                format!("{column} = {} is not a mode number (1, 2, …)", shown(value)),
            ))
        }
    }
}

/// Splits a line into its numbers: separated by whitespace, or run together
/// in fixed-width columns (a new number starts at a sign that does not
/// follow an exponent letter). Returns the offending token on failure.
fn split_numbers(line: &str) -> std::result::Result<Vec<f64>, String> {
    let mut numbers = Vec::new();
    for token in line.split_whitespace() {
        let token_bytes = token.as_bytes();
        let mut start = 0;
        for index in 1..=token_bytes.len() {
            let at_end = index == token_bytes.len();
            let new_number = !at_end
                && matches!(token_bytes[index], b'+' | b'-')
                && !matches!(token_bytes[index - 1], b'e' | b'E' | b'd' | b'D');
            if at_end || new_number {
                let piece = &token[start..index];
                let value: f64 = piece
                    .replace(['d', 'D'], "e")
                    .parse()
                    .map_err(|_| piece.to_owned())?;
                if !value.is_finite() {
                    return Err(piece.to_owned());
                }
                numbers.push(value);
                start = index;
            }
        }
    }
    Ok(numbers)
}

/// The frequency of a period column: ω = 2π/PER for PER > 0.
fn frequency_of(table: &Table<'_>, line: usize, period: f64) -> Result<f64> {
    if period > 0.0 {
        let omega = TAU / period;
        if omega.is_finite() {
            Ok(omega)
        } else {
            Err(table.error(
                line,
                format!(
                    "period {} s is too short: ω = 2π/PER is not finite",
                    shown(period)
                ),
            ))
        }
    } else {
        Err(table.error(
            line,
            format!(
                "period {} s is not positive (−1 and 0 are the zero- and infinite-frequency rows of a .1 file only)",
                shown(period)
            ),
        ))
    }
}

/// Frequencies keyed by their bit pattern, so that rows of one period
/// gather exactly.
type ByFrequency<T> = BTreeMap<u64, T>;

/// One period's radiation rows: per (row, column) mode pair, (A, B, line).
type RadiationRows = BTreeMap<(usize, usize), (f64, f64, usize)>;

/// One heading and period's excitation rows: per mode, (X, line).
type ExcitationRows = BTreeMap<usize, (Complex<f64>, usize)>;

/// The `.1` rows of the limiting frequencies.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum LimitRow {
    /// PER = −1: ω = 0.
    Zero,
    /// PER = 0: ω = ∞.
    Infinite,
}

impl LimitRow {
    fn of(period: f64) -> Option<Self> {
        if period.to_bits() == (-1.0f64).to_bits() {
            Some(LimitRow::Zero)
        } else if period.abs().to_bits() == 0.0f64.to_bits() {
            Some(LimitRow::Infinite)
        } else {
            None
        }
    }
}

/// Reads a `.1` file's text (`file` names it in messages).
///
/// # Errors
/// [`HydroError::Wamit`] for a line that is not a row of numbers, a row of
/// the wrong length, a mode that is not a mode, a pair given twice, a
/// frequency missing a pair the others have, no roll–roll row; the
/// [`RadiationCoefficients`] checks on the result.
pub fn parse_radiation(
    text: &str,
    file: &str,
    scaling: WamitScaling,
) -> Result<RadiationCoefficients> {
    let scaling = scaling.check()?;
    let table = Table { file };
    // Per frequency, per (i, j): (A, B, line).
    let mut rows: ByFrequency<RadiationRows> = BTreeMap::new();
    let mut zero: BTreeMap<(usize, usize), (f64, usize)> = BTreeMap::new();
    let mut infinite: BTreeMap<(usize, usize), (f64, usize)> = BTreeMap::new();
    for row in table.rows(text) {
        let (line, numbers) = row?;
        let period = numbers[0];
        // PER = −1 and 0 are written as exact numbers: mark the limit rows.
        let limit = LimitRow::of(period);
        let limit_row = limit.is_some();
        let expected = if limit_row { 4..=5 } else { 5..=5 };
        if !expected.contains(&numbers.len()) {
            return Err(table.error(
                line,
                format!(
                    "expected `PER I J A B` (`PER I J A` for PER = −1 or 0), got {} numbers",
                    numbers.len()
                ),
            ));
        }
        let i = table.mode(line, numbers[1], "I")?;
        let j = table.mode(line, numbers[2], "J")?;
        let (Some(row_index), Some(column_index)) = (database_index(i), database_index(j)) else {
            continue;
        };
        let power = 3 + i32::from(is_rotation(i)) + i32::from(is_rotation(j));
        let mass_scale = scaling.density * scaling.length.powi(power);
        let added_mass = table.scaled(line, "A", numbers[3], mass_scale)?;
        let key = if scaling.radiating_mode_first {
            (column_index, row_index)
        } else {
            (row_index, column_index)
        };
        let duplicate = |previous: usize| {
            table.error(
                line,
                format!(
                    "the pair I = {i}, J = {j} at PER = {} repeats line {previous}",
                    shown(period)
                ),
            )
        };
        if limit_row {
            let target = match limit {
                Some(LimitRow::Zero) => &mut zero,
                _ => &mut infinite,
            };
            if let Some((_, previous)) = target.insert(key, (added_mass, line)) {
                return Err(duplicate(previous));
            }
            continue;
        }
        let omega = frequency_of(&table, line, period)?;
        let damping = table.scaled(line, "B", numbers[4], mass_scale * omega)?;
        let entry = rows.entry(omega.to_bits()).or_default();
        if let Some((_, _, previous)) = entry.insert(key, (added_mass, damping, line)) {
            return Err(duplicate(previous));
        }
    }
    let roll = (crate::database::ROLL, crate::database::ROLL);
    if rows.is_empty() {
        return Err(table.error(0, "no row of sway or roll at a positive period"));
    }
    // Every period must carry the same mode pairs: those any period has.
    let pairs: std::collections::BTreeSet<(usize, usize)> = rows
        .values()
        .flat_map(|entries| entries.keys().copied())
        .collect();
    if !pairs.contains(&roll) {
        return Err(table.error(0, "no roll–roll (I = 4, J = 4) row"));
    }
    let mut frequencies = Vec::with_capacity(rows.len());
    let mut added_mass = Vec::with_capacity(rows.len());
    let mut damping = Vec::with_capacity(rows.len());
    // Bit patterns of positive floats sort as the floats do.
    for (bits, entries) in &rows {
        let omega = f64::from_bits(*bits);
        if let Some(missing) = pairs.iter().find(|pair| !entries.contains_key(pair)) {
            let line = entries.values().map(|entry| entry.2).min().unwrap_or(0);
            return Err(table.error(
                line,
                format!(
                    "the period {:.6} s has no row I = {}, J = {}, which other periods have",
                    TAU / omega,
                    wamit_mode(missing.0),
                    wamit_mode(missing.1)
                ),
            ));
        }
        let mut a = Matrix2::zeros();
        let mut b = Matrix2::zeros();
        for (&(r, c), &(mass, damp, _)) in entries {
            a[(r, c)] = mass;
            b[(r, c)] = damp;
        }
        frequencies.push(omega);
        added_mass.push(a);
        damping.push(b);
    }
    let mut radiation = RadiationCoefficients::new(frequencies, added_mass, damping)
        .map_err(|error| table.whole(error))?;
    for (limit, name, is_zero) in [(&zero, "zero", true), (&infinite, "infinite", false)] {
        if limit.is_empty() {
            continue;
        }
        if let Some(missing) = pairs.iter().find(|pair| !limit.contains_key(pair)) {
            let line = limit.values().map(|entry| entry.1).min().unwrap_or(0);
            return Err(table.error(
                line,
                format!(
                    "the {name}-frequency rows have no I = {}, J = {}, which the periods have",
                    wamit_mode(missing.0),
                    wamit_mode(missing.1)
                ),
            ));
        }
        let mut a = Matrix2::zeros();
        for (&(r, c), &(mass, _)) in limit {
            a[(r, c)] = mass;
        }
        radiation = if is_zero {
            radiation.with_added_mass_zero(a)
        } else {
            radiation.with_added_mass_infinite(a)
        }
        .map_err(|error| table.whole(error))?;
    }
    Ok(radiation)
}

/// Reads a `.3` file's text (or a `.2`, `.3fk`, `.3sc`: same layout).
///
/// # Errors
/// [`HydroError::Wamit`] for a malformed row, a modulus that disagrees with
/// the real and imaginary parts, a value given twice, a heading or frequency
/// missing a value the others have, no roll row.
pub fn parse_excitation(
    text: &str,
    file: &str,
    scaling: WamitScaling,
) -> Result<ExcitationCoefficients> {
    let scaling = scaling.check()?;
    let table = Table { file };
    // Per heading (bits of the degrees as written), per frequency, per mode.
    let mut values: BTreeMap<i64, (f64, ByFrequency<ExcitationRows>)> = BTreeMap::new();
    for row in table.rows(text) {
        let (line, numbers) = row?;
        if numbers.len() != 7 {
            return Err(table.error(
                line,
                format!(
                    "expected `PER BETA I |X| phase Re Im`, got {} numbers",
                    numbers.len()
                ),
            ));
        }
        let omega = frequency_of(&table, line, numbers[0])?;
        let beta_deg = numbers[1];
        if !(-180.0..=360.0).contains(&beta_deg) {
            return Err(table.error(
                line,
                format!(
                    "heading BETA = {}° is outside [−180°, 360°]",
                    shown(beta_deg)
                ),
            ));
        }
        let mode = table.mode(line, numbers[2], "I")?;
        let (modulus, real, imaginary) = (numbers[3], numbers[5], numbers[6]);
        let norm = real.hypot(imaginary);
        if (norm - modulus).abs() > MODULUS_TOLERANCE * modulus.abs().max(norm) + 1e-12 {
            return Err(table.error(
                line,
                format!(
                    "|X| = {} disagrees with |Re + i Im| = {}",
                    shown(modulus),
                    shown(norm)
                ),
            ));
        }
        let Some(index) = database_index(mode) else {
            continue;
        };
        let power = if is_rotation(mode) { 3 } else { 2 };
        let scale = scaling.density * scaling.gravity * scaling.length.powi(power);
        // Headings gather by their value to a micro-degree.
        let heading_key = (beta_deg * 1e6).round() as i64;
        let (_, by_frequency) = values
            .entry(heading_key)
            .or_insert((beta_deg.to_radians(), BTreeMap::new()));
        let value = Complex::new(
            table.scaled(line, "Re X", real, scale)?,
            table.scaled(line, "Im X", imaginary, scale)?,
        );
        let entry = by_frequency.entry(omega.to_bits()).or_default();
        if let Some((_, previous)) = entry.insert(index, (value, line)) {
            return Err(table.error(
                line,
                format!(
                    "mode {mode} at PER = {}, BETA = {}° repeats line {previous}",
                    shown(numbers[0]),
                    shown(beta_deg)
                ),
            ));
        }
    }
    let Some((_, (_, first))) = values.iter().next() else {
        return Err(table.error(0, "no row of sway or roll"));
    };
    let frequency_keys: Vec<u64> = first.keys().copied().collect();
    let modes: Vec<usize> = first
        .values()
        .next()
        .map(|m| m.keys().copied().collect())
        .unwrap_or_default();
    if !modes.contains(&crate::database::ROLL) {
        return Err(table.error(0, "no roll (I = 4) row"));
    }
    let mut headings = Vec::with_capacity(values.len());
    let mut force = Vec::with_capacity(values.len() * frequency_keys.len());
    for (heading, by_frequency) in values.values() {
        let complete = by_frequency.len() == frequency_keys.len()
            && frequency_keys.iter().all(|key| {
                by_frequency.get(key).is_some_and(|entry| {
                    entry.len() == modes.len() && modes.iter().all(|m| entry.contains_key(m))
                })
            });
        if !complete {
            let line = by_frequency
                .values()
                .flat_map(|entry| entry.values().map(|v| v.1))
                .min()
                .unwrap_or(0);
            return Err(table.error(
                line,
                format!(
                    "the heading {:.3}° lacks some of the periods or modes the first heading has",
                    heading.to_degrees()
                ),
            ));
        }
        headings.push(*heading);
        for key in &frequency_keys {
            let entry = &by_frequency[key];
            let mut value = Vector2::new(Complex::new(0.0, 0.0), Complex::new(0.0, 0.0));
            for (&mode, &(x, _)) in entry {
                value[mode] = x;
            }
            force.push(value);
        }
    }
    let frequencies = frequency_keys
        .iter()
        .map(|bits| f64::from_bits(*bits))
        .collect();
    ExcitationCoefficients::new(frequencies, headings, force).map_err(|error| table.whole(error))
}

/// Reads a `.hst` file's text: the roll–roll stiffness C44, N m/rad.
///
/// # Errors
/// [`HydroError::Wamit`] for a malformed row, a pair given twice, no
/// roll–roll row.
pub fn parse_roll_stiffness(text: &str, file: &str, scaling: WamitScaling) -> Result<f64> {
    let scaling = scaling.check()?;
    let table = Table { file };
    let mut roll = None;
    for row in table.rows(text) {
        let (line, numbers) = row?;
        if numbers.len() != 3 {
            return Err(table.error(
                line,
                format!("expected `I J C`, got {} numbers", numbers.len()),
            ));
        }
        let i = table.mode(line, numbers[0], "I")?;
        let j = table.mode(line, numbers[1], "J")?;
        if (i, j) == (4, 4) {
            if let Some((_, previous)) = roll {
                return Err(table.error(
                    line,
                    format!("the pair I = 4, J = 4 repeats line {previous}"),
                ));
            }
            let scale = scaling.density * scaling.gravity * scaling.length.powi(4);
            roll = Some((table.scaled(line, "C", numbers[2], scale)?, line));
        }
    }
    roll.map(|(stiffness, _)| stiffness)
        .ok_or_else(|| table.error(0, "no roll–roll (I = 4, J = 4) row"))
}

/// Reads `<base>.1` and, if they exist, `<base>.3` and `<base>.hst` into a
/// database: `base` is the path without the extension
/// (`data/jh750/jh750` for `data/jh750/jh750.1`).
///
/// # Errors
/// [`HydroError::Wamit`] for a file that cannot be read (line 0) or is
/// malformed (its line), as the parsers.
pub fn read_database(
    base: impl AsRef<Path>,
    scaling: WamitScaling,
) -> Result<HydrodynamicDatabase> {
    let base = base.as_ref();
    let path_with = |extension: &str| {
        let mut name = base.as_os_str().to_owned();
        name.push(extension);
        std::path::PathBuf::from(name)
    };
    let radiation_path = path_with(".1");
    let radiation = parse_radiation(
        &read_text(&radiation_path)?,
        &radiation_path.display().to_string(),
        scaling,
    )?;
    let excitation_path = path_with(".3");
    let excitation = if excitation_path.exists() {
        Some(parse_excitation(
            &read_text(&excitation_path)?,
            &excitation_path.display().to_string(),
            scaling,
        )?)
    } else {
        None
    };
    let stiffness_path = path_with(".hst");
    let roll_stiffness = if stiffness_path.exists() {
        Some(parse_roll_stiffness(
            &read_text(&stiffness_path)?,
            &stiffness_path.display().to_string(),
            scaling,
        )?)
    } else {
        None
    };
    Ok(HydrodynamicDatabase {
        radiation,
        excitation,
        roll_stiffness,
        density: scaling.density,
        gravity: scaling.gravity,
    })
}

fn read_text(path: &Path) -> Result<String> {
    let failure = |message: String| HydroError::Wamit {
        file: path.display().to_string(),
        line: 0,
        message,
    };
    let size = std::fs::metadata(path)
        .map_err(|error| failure(error.to_string()))?
        .len();
    if size > MAX_FILE_BYTES {
        return Err(failure(format!(
            "{size} bytes is above the {MAX_FILE_BYTES}-byte limit"
        )));
    }
    std::fs::read_to_string(path).map_err(|error| failure(error.to_string()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::database::{ROLL, SWAY};

    const SCALING: WamitScaling = WamitScaling {
        length: 2.0,
        density: 1000.0,
        gravity: 9.81,
        radiating_mode_first: false,
    };

    #[test]
    fn numbers_run_together_in_fixed_columns_split_at_their_signs() {
        assert_eq!(
            split_numbers(" 1.5E+00-2.5e-01 -3.0D+01\t4").unwrap(),
            vec![1.5, -0.25, -30.0, 4.0]
        );
        assert_eq!(split_numbers("1.0 nan").unwrap_err(), "nan");
        assert_eq!(split_numbers("1.0 2.0x").unwrap_err(), "2.0x");
    }

    #[test]
    fn radiation_rows_scale_by_their_powers_of_ulen() {
        // Sway–sway k = 3, sway–roll k = 4, roll–roll k = 5; B also by ω.
        let text = "\
            2.0 2 2 1.0 0.5\n 2.0 2 4 0.1 0.05\n 2.0 4 2 0.1 0.05\n 2.0 4 4 0.2 0.02\n\
            1.0 2 2 1.1 0.6\n 1.0 2 4 0.1 0.06\n 1.0 4 2 0.1 0.06\n 1.0 4 4 0.3 0.03\n\
            2.0 3 3 9.0 9.0\n";
        let radiation = parse_radiation(text, "t.1", SCALING).unwrap();
        let omega = TAU / 2.0;
        assert_eq!(radiation.frequencies(), &[TAU / 2.0, TAU]);
        let (a, b) = (radiation.added_mass()[0], radiation.damping()[0]);
        assert!((a[(SWAY, SWAY)] - 1.0 * 1000.0 * 8.0).abs() < 1e-9);
        assert!((a[(SWAY, ROLL)] - 0.1 * 1000.0 * 16.0).abs() < 1e-9);
        assert!((a[(ROLL, ROLL)] - 0.2 * 1000.0 * 32.0).abs() < 1e-9);
        assert!((b[(ROLL, ROLL)] - 0.02 * 1000.0 * 32.0 * omega).abs() < 1e-9);
        assert!((b[(ROLL, SWAY)] - 0.05 * 1000.0 * 16.0 * omega).abs() < 1e-9);
        assert!(radiation.added_mass_infinite().is_none());
    }

    #[test]
    fn malformed_radiation_files_name_their_line() {
        let cases = [
            ("1.0 4 4 0.2\n", "line 1", "numbers"),
            (
                "1.0 4 4 0.2 0.1\n1.0 4 4 0.2 0.1\n",
                "line 2",
                "repeats line 1",
            ),
            ("1.0 4.5 4 0.2 0.1\n", "line 1", "mode number"),
            ("-2.0 4 4 0.2 0.1\n", "line 1", "not positive"),
            ("1.0 2 2 0.2 0.1\n2.0 2 2 0.2 0.1\n", "bad.1:", "roll–roll"),
            (
                "1.0 4 4 0.2 0.1\n1.0 2 2 0.2 0.1\n2.0 4 4 0.2 0.1\n",
                "line 3",
                "no row I = 2, J = 2",
            ),
            (
                "1.0 4 4 0.2 0.1\n2.0 4 4 inf 0.1\n",
                "line 2",
                "not a number",
            ),
            ("1.0 4 4 0.2 0.1\n", "database", "two frequencies"),
        ];
        for (text, line, words) in cases {
            let message = parse_radiation(text, "bad.1", SCALING)
                .unwrap_err()
                .to_string();
            assert!(
                message.contains(line) && message.contains(words),
                "{text:?}: {message}"
            );
        }
    }

    #[test]
    fn excitation_reads_headings_in_radians_and_checks_the_modulus() {
        let line = |per: f64, beta: f64, mode: u8, re: f64, im: f64| {
            let modulus = f64::hypot(re, im);
            format!(
                "{per} {beta} {mode} {modulus:.8e} {:.4} {re:.8e} {im:.8e}\n",
                im.atan2(re).to_degrees()
            )
        };
        let mut text = String::new();
        for beta in [90.0, 0.0] {
            for per in [2.0, 4.0] {
                text += &line(per, beta, 2, 1.0, 2.0);
                text += &line(per, beta, 4, 0.5 * per, -0.25);
                text += &line(per, beta, 3, 7.0, 7.0);
            }
        }
        let excitation = parse_excitation(&text, "t.3", SCALING).unwrap();
        assert_eq!(excitation.headings(), &[0.0, 90f64.to_radians()]);
        assert_eq!(excitation.frequencies(), &[TAU / 4.0, TAU / 2.0]);
        // Moments scale by ρ g L³, forces by ρ g L².
        let roll = excitation.value(1, 1)[ROLL];
        let moment_scale = 1000.0 * 9.81 * 8.0;
        assert!((roll - Complex::new(1.0, -0.25) * moment_scale).norm() < 1e-6);
        let sway = excitation.value(0, 0)[SWAY];
        assert!((sway - Complex::new(1.0, 2.0) * 1000.0 * 9.81 * 4.0).norm() < 1e-6);

        let wrong_modulus = "2.0 90 4 3.0 0.0 1.0 0.0\n";
        let message = parse_excitation(wrong_modulus, "t.3", SCALING)
            .unwrap_err()
            .to_string();
        assert!(
            message.contains("line 1") && message.contains("disagrees"),
            "{message}"
        );
        let short = "2.0 90 4 1.0 0.0 1.0\n";
        let message = parse_excitation(short, "t.3", SCALING)
            .unwrap_err()
            .to_string();
        assert!(
            message.contains("line 1") && message.contains("numbers"),
            "{message}"
        );
    }

    #[test]
    fn hydrostatic_roll_stiffness_scales_by_rho_g_l4() {
        let text = "3 3 1.0\n4 4 0.125\n5 5 3.0\n";
        let c44 = parse_roll_stiffness(text, "t.hst", SCALING).unwrap();
        assert!((c44 - 0.125 * 1000.0 * 9.81 * 16.0).abs() < 1e-9);
        let message = parse_roll_stiffness("3 3 1.0\n", "t.hst", SCALING)
            .unwrap_err()
            .to_string();
        assert!(message.contains("roll–roll"), "{message}");
        let message = parse_roll_stiffness("4 4\n", "t.hst", SCALING)
            .unwrap_err()
            .to_string();
        assert!(message.contains("t.hst, line 1"), "{message}");
    }

    #[test]
    fn a_missing_file_is_named() {
        let message = read_database("/nonexistent/boat", WamitScaling::default())
            .unwrap_err()
            .to_string();
        assert!(message.contains("boat.1"), "{message}");
    }
}
