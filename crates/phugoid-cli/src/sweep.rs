//! `phugoid sweep` (to be written).

use crate::UserError;

/// Arguments of `phugoid sweep`.
#[derive(clap::Args)]
pub struct Args {}

/// Run `phugoid sweep`.
pub fn run(_args: Args) -> Result<(), UserError> {
    Err(UserError("phugoid sweep: not implemented yet".into()))
}
