//! `phugoid analyze` (to be written).

use crate::UserError;

/// Arguments of `phugoid analyze`.
#[derive(clap::Args)]
pub struct Args {}

/// Run `phugoid analyze`.
pub fn run(_args: Args) -> Result<(), UserError> {
    Err(UserError("phugoid analyze: not implemented yet".into()))
}
