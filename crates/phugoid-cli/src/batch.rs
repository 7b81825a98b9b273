//! `phugoid batch` (to be written).

use crate::UserError;

/// Arguments of `phugoid batch`.
#[derive(clap::Args)]
pub struct Args {}

/// Run `phugoid batch`.
pub fn run(_args: Args) -> Result<(), UserError> {
    Err(UserError("phugoid batch: not implemented yet".into()))
}
