//! Case files (TOML, SI units), CSV rows and keyword arguments into a [`CaseSpec`] (feature `files`).
//!
//! A case is either the eight dimensionless derivatives (`[derivatives]`, optionally with `cd_over_cl` and
//! the reference scales `airspeed` and `chord`), or dimensional data: `[aircraft]` (`mass` or `weight`,
//! `wing_area`, `chord`, `iyy`), `[condition]` (`airspeed`, `density` or `altitude`, optional `gravity`),
//! `[aero]` (`cl, cd, cl_alpha, cd_alpha, cm_alpha, cm_q`, or a drag polar `cd0, oswald, aspect_ratio` in
//! place of `cd` and `cd_alpha`, with `cl` then optional: without it C_L comes from trim) and optional
//! `[thrust]` (`thrust`, and `dthrust_dv, angle, x_offset, z_offset` defaulting to 0). A dimensional case
//! may add `[control]` (`cl_de, cd_de, cm_de` per radian of elevator, defaulting to 0), read by
//! [`RawCase::control`] for time responses.
//!
//! - [`keys`]: every key once ([`KEYS`]: table, name, Python argument, unit, default, what it excludes);
//! - [`RawCase`]: a case as written and the rules that make it a [`CaseSpec`];
//! - [`Form`]: the flat names of CSV columns and Python keyword arguments;
//! - [`parse`] / [`read`]: the TOML reader, whose errors carry file, line and column.

mod columns;
mod flat;
pub mod keys;
mod load;
mod name_keys;
mod quantity;
mod raw;
mod set;
mod toml_reader;
mod units;

pub use columns::{CaseColumn, DerivativeChunk, DerivativeTable};
pub use flat::{
    control_arguments, derivative_columns, dimensional_arguments, dimensional_columns, Form,
};
pub use keys::{Group, Key, NameKey, NameKind, Need, Quantity, Table, KEYS, NAME_KEYS};
pub use load::{load, CaseSources, LoadError, LoadedCase};
pub use raw::{CaseError, RawCase, StructureReason};
pub use set::{resolve_key, KeySet, SetError};
pub use toml_reader::{Document, ImportTable, Position, TomlError};
pub use units::{AngleUnit, UnitSystem, Units};

use crate::CaseSpec;
use std::path::Path;

/// Why a case file cannot be read. Every message starts with the file's name.
#[derive(Debug, thiserror::Error)]
pub enum CaseFileError {
    /// The file cannot be opened or read.
    #[error("cannot read {file}: {source}")]
    Io {
        /// The file.
        file: String,
        /// Why.
        source: std::io::Error,
    },
    /// The bytes are not UTF-8.
    #[error("{file}: not UTF-8 text (byte {byte}): expected a TOML case file")]
    NotUtf8 {
        /// The file.
        file: String,
        /// The first byte that is not.
        byte: usize,
    },
    /// Nothing but white space.
    #[error("{file}: the file is empty: expected a TOML case file with [derivatives] or [aircraft], [condition], [aero]")]
    Empty {
        /// The file.
        file: String,
    },
    /// Not TOML, an unknown table or key, or a value that is not a number.
    #[error("{file}{}: {}", position_text(&.error.position), toml_text(.error))]
    Toml {
        /// The file.
        file: String,
        /// What and where.
        error: TomlError,
    },
    /// An `[import]` table where the case is read from text alone: its paths are relative to the case
    /// file, so only [`load`] (which has the path) reads it.
    #[error("{file}: [import] names files relative to the case file: expected the case file read by its path (phugoid analyze FILE, Case.from_toml(path))")]
    ImportWithoutPath {
        /// The file.
        file: String,
    },
    /// Valid TOML that is not a case (a missing or conflicting key, a value out of its domain).
    #[error("{file}: {reason}")]
    Case {
        /// The file.
        file: String,
        /// Why.
        reason: CaseError,
    },
}

fn position_text(p: &Option<Position>) -> String {
    p.as_ref()
        .map_or(String::new(), |p| format!(":{}:{}", p.line, p.column))
}

fn toml_text(e: &TomlError) -> String {
    match &e.position {
        Some(p) => format!("{} (in `{}`)", e.message, p.source),
        None => e.message.clone(),
    }
}

/// A case file's text as written (keys in its `[units]`, its `[import]`). `file` names it in errors.
pub fn parse_document(text: &str, file: &str) -> Result<Document, CaseFileError> {
    toml_reader::document(text).map_err(|error| CaseFileError::Toml {
        file: file.to_owned(),
        error,
    })
}

/// The raw case of a case file's text, in SI and radians (converted once, here, from its `[units]`).
/// `file` names it in errors. An `[import]` table is not read here (see [`load`]).
pub fn parse_raw(text: &str, file: &str) -> Result<RawCase, CaseFileError> {
    without_import(parse_document(text, file)?, file)
}

/// The keys of a document read without its path, in SI: an `[import]` is an error there.
fn without_import(doc: Document, file: &str) -> Result<RawCase, CaseFileError> {
    if doc.import != ImportTable::default() {
        return Err(CaseFileError::ImportWithoutPath {
            file: file.to_owned(),
        });
    }
    Ok(doc.units.to_si(&doc.raw))
}

/// Parse a case file's text. `file` names it in errors.
pub fn parse(text: &str, file: &str) -> Result<CaseSpec, CaseFileError> {
    parse_raw(text, file)?
        .to_spec()
        .map_err(|reason| CaseFileError::Case {
            file: file.to_owned(),
            reason,
        })
}

/// A case file's bytes as written: UTF-8 (a leading byte-order mark, which editors write, is accepted),
/// not empty, TOML.
pub fn document_from_bytes(bytes: &[u8], file: &str) -> Result<Document, CaseFileError> {
    let text = std::str::from_utf8(bytes).map_err(|e| CaseFileError::NotUtf8 {
        file: file.to_owned(),
        byte: e.valid_up_to(),
    })?;
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    if text.trim().is_empty() {
        return Err(CaseFileError::Empty {
            file: file.to_owned(),
        });
    }
    parse_document(text, file)
}

/// The raw case of a case file's bytes (see [`document_from_bytes`]), in SI and radians.
pub fn raw_from_bytes(bytes: &[u8], file: &str) -> Result<RawCase, CaseFileError> {
    without_import(document_from_bytes(bytes, file)?, file)
}

/// A case from a case file's bytes (see [`raw_from_bytes`]), checked.
pub fn from_bytes(bytes: &[u8], file: &str) -> Result<CaseSpec, CaseFileError> {
    raw_from_bytes(bytes, file)?
        .to_spec()
        .map_err(|reason| CaseFileError::Case {
            file: file.to_owned(),
            reason,
        })
}

/// Read and check a case file, with its `[import]` (see [`load`]).
pub fn read(path: &Path) -> Result<CaseSpec, LoadError> {
    load(&CaseSources {
        file: Some(path.to_path_buf()),
        ..CaseSources::default()
    })
    .map(|c| c.spec)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::LiftDrag;

    // The fixture of the CLI-parity tests too; its one comment line keeps every line number below.
    const MOF: &str = include_str!("../../../../tests/data/mechanics_of_flight.toml");

    fn err(text: &str) -> String {
        parse(text, "t").unwrap_err().to_string()
    }

    #[test]
    fn dimensional_case_parses() {
        let spec = parse(MOF, "t").unwrap();
        assert!(matches!(spec, CaseSpec::Dimensional(_)));
        assert!(spec.model().is_ok());
    }

    #[test]
    fn integers_are_numbers() {
        let text = MOF.replace("airspeed = 54.864", "airspeed = 55");
        assert!(parse(&text, "t").is_ok());
    }

    #[test]
    fn mass_and_weight_conflict() {
        let e = err(&MOF.replace("weight = 12454.9", "weight = 12454.9\nmass = 1270"));
        assert_eq!(
            e,
            "t: aircraft.mass and aircraft.weight are both given: expected one of them"
        );
    }

    #[test]
    fn unknown_key_has_line_and_column() {
        let e = err(&MOF.replace("cm_q = -9.95", "cm_qq = -9.95"));
        assert!(e.contains("cm_qq") && e.starts_with("t:16:1:"), "{e}");
        // The expected names are the table's, from the key table.
        let names = Table::Aero.key_names().join("`, `");
        assert!(e.contains(&format!("expected one of `{names}`")), "{e}");
    }

    #[test]
    fn a_value_that_is_not_a_number_is_placed_at_the_value() {
        let e = err(&MOF.replace("cl = 0.393", "cl = \"high\""));
        assert!(
            e.starts_with("t:11:6:") && e.contains("expected a number"),
            "{e}"
        );
    }

    #[test]
    fn thrust_without_thrust_is_missing() {
        let e = err(&format!("{MOF}[thrust]\nangle = 0.1\n"));
        assert_eq!(e, "t: thrust.thrust is missing: expected a number in N");
        let e = err(&format!("{MOF}[thrust]\n"));
        assert_eq!(e, "t: thrust.thrust is missing: expected a number in N");
    }

    #[test]
    fn polar_without_cl_trims() {
        let text = MOF
            .replace("cl = 0.393\n", "")
            .replace(
                "cd = 0.05\n",
                "cd0 = 0.03\noswald = 0.8\naspect_ratio = 6.0\n",
            )
            .replace("cd_alpha = 0.35\n", "");
        let spec = parse(&text, "t").unwrap();
        match spec {
            CaseSpec::Dimensional(d) => {
                assert!(matches!(d.lift_drag, LiftDrag::Polar { cl: None, .. }))
            }
            _ => panic!("dimensional expected"),
        }
    }

    #[test]
    fn file_level_errors_name_the_file() {
        assert!(matches!(
            from_bytes(b"\xff[aero]", "t"),
            Err(CaseFileError::NotUtf8 { byte: 0, .. })
        ));
        assert!(matches!(
            from_bytes(b"\xef\xbb\xbf \n", "t"),
            Err(CaseFileError::Empty { .. })
        ));
        assert!(from_bytes(format!("\u{feff}{MOF}").as_bytes(), "t").is_ok());
    }

    #[test]
    fn control_derivatives_are_optional_and_read() {
        let raw = parse_raw(&format!("{MOF}[control]\ncm_de = -1.1\ncl_de = 0.4\n"), "t").unwrap();
        assert!(raw.to_spec().is_ok());
        let c = raw.control().unwrap();
        assert_eq!((c.cl_de, c.cd_de, c.cm_de), (0.4, 0.0, -1.1));
        assert!(parse_raw(MOF, "t").unwrap().control().unwrap().is_zero());
        let e = err("[derivatives]\nrx = 1\n[control]\ncm_de = -1\n");
        assert!(e.contains("[control]) are both given"), "{e}");
    }

    #[test]
    fn class_and_category_are_read_and_bad_names_are_placed_at_the_value() {
        use crate::handling::{Category, Class, Criteria};
        let text = MOF
            .replace("iyy = 4067.5", "iyy = 4067.5\nclass = \"II-L\"")
            .replace("density = 1.2251", "density = 1.2251\ncategory = \"C\"");
        let raw = parse_raw(&text, "t").unwrap();
        assert_eq!(raw.criteria().class, Some(Class::IIL));
        assert_eq!(raw.criteria().category, Some(Category::C));
        assert!(raw.to_spec().is_ok());
        assert_eq!(parse_raw(MOF, "t").unwrap().criteria(), Criteria::default());
        let e = err(&MOF.replace("density = 1.2251", "density = 1.2251\ncategory = \"D\""));
        assert!(
            e.starts_with("t:10:12:")
                && e.contains("condition.category = \"D\"")
                && e.contains("A, B, C"),
            "{e}"
        );
        let e = err(&MOF.replace("iyy = 4067.5", "iyy = 4067.5\nclass = 2"));
        assert!(
            e.starts_with("t:7:9:") && e.contains("aircraft.class: expected a string"),
            "{e}"
        );
        // The "expected one of" list of a table names its name keys too.
        let e = err(&MOF.replace("iyy = 4067.5", "iyy = 4067.5\nclas = \"I\""));
        assert!(e.contains("`iyy`, `class`"), "{e}");
    }

    /// Every key of the table is read from TOML into its slot, and from a flat name into the same slot.
    #[test]
    fn every_key_is_read_by_toml_and_by_its_flat_names() {
        for (i, k) in KEYS.iter().enumerate() {
            let text = format!("[{}]\n{} = 1.5\n", k.table, k.name);
            let raw = parse_raw(&text, "t").unwrap();
            assert_eq!(raw.get(i), Some(1.5), "{}", k.field());
            assert_eq!(raw.given().count(), 1);
            let form = match k.table {
                Table::Derivatives => Form::Derivatives,
                Table::DimensionalDerivatives => Form::DimensionalDerivatives,
                _ => Form::Dimensional,
            };
            // A time response's control derivatives are no column of a table of airplanes.
            let flat = (k.table != Table::Control).then_some(i);
            assert_eq!(form.slot(k.name), flat);
            assert_eq!(form.slot_of_argument(k.argument), flat);
        }
    }
}
