//! Output files written whole or not at all: into a temporary file beside the target, then renamed.

use crate::UserError;
use std::io::Write;
use std::path::Path;

/// Write `path` atomically: `fill` writes the content into a temporary file in the same directory, which
/// is renamed over `path` only when `fill` and the flush succeed. On any error no file is left behind.
pub fn write_atomically(
    path: &Path,
    fill: impl FnOnce(&mut dyn Write) -> Result<(), UserError>,
) -> Result<(), UserError> {
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    let mut tmp = tempfile::NamedTempFile::new_in(dir)
        .map_err(|e| UserError(format!("cannot write {}: {e}", path.display())))?;
    {
        let mut w = std::io::BufWriter::new(tmp.as_file_mut());
        fill(&mut w)?;
        w.flush()
            .map_err(|e| UserError(format!("cannot write {}: {e}", path.display())))?;
    }
    set_output_mode(tmp.as_file(), path)?;
    tmp.as_file()
        .sync_all()
        .map_err(|e| UserError(format!("cannot write {}: {e}", path.display())))?;
    tmp.persist(path)
        .map_err(|e| UserError(format!("cannot write {}: {}", path.display(), e.error)))?;
    Ok(())
}

/// Give a temporary output file the permissions of the file it will replace, or the usual `0644` of a new
/// file: a temporary file is created private (`0600`).
pub fn set_output_mode(file: &std::fs::File, path: &Path) -> Result<(), UserError> {
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        let mode = std::fs::metadata(path).map_or(0o644, |m| m.permissions().mode() & 0o7777);
        file.set_permissions(std::fs::Permissions::from_mode(mode))
            .map_err(|e| UserError(format!("cannot write {}: {e}", path.display())))?;
    }
    #[cfg(not(unix))]
    let _ = (file, path);
    Ok(())
}
