//! Output files written whole or not at all: into a temporary file beside the target, then renamed.

use crate::UserError;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// Temporary files being written, removed by the interrupt handler (Ctrl-C, SIGTERM) before it exits.
static PENDING: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

/// On Ctrl-C or SIGTERM: remove the temporary files being written (the targets are only ever replaced by a
/// rename of a complete file), say so, exit with code 130.
pub fn install_interrupt_cleanup() {
    let _ = ctrlc::set_handler(|| {
        if let Ok(pending) = PENDING.lock() {
            for p in pending.iter() {
                let _ = std::fs::remove_file(p);
            }
        }
        eprintln!("interrupted: no partial output left");
        std::process::exit(130);
    });
}

/// A temporary file registered with the interrupt handler while it lives.
pub struct PendingFile {
    /// The file.
    pub file: tempfile::NamedTempFile,
    registration: Registration,
    /// The flush to disk running behind the writing ([`PendingFile::sync_behind`]), and the first error
    /// one of them met.
    behind: Option<std::thread::JoinHandle<std::io::Result<()>>>,
    behind_error: Option<std::io::Error>,
}

/// Unregisters its path from the interrupt handler when dropped.
struct Registration(PathBuf);

impl Drop for Registration {
    fn drop(&mut self) {
        if let Ok(mut pending) = PENDING.lock() {
            pending.retain(|p| *p != self.0);
        }
    }
}

impl PendingFile {
    /// A temporary file beside `target` (same directory, so the final rename is atomic), ending in `suffix`.
    /// A device or pipe (`/dev/null`) is copied into, never renamed over, so its temporary file goes to the
    /// system's temporary directory: beside it would be `/dev`, a tmpfs holding the whole output in memory.
    pub fn beside(target: &Path, suffix: &str) -> Result<Self, UserError> {
        let system_temp;
        let dir = match target.parent() {
            _ if is_device_or_pipe(target) => {
                system_temp = std::env::temp_dir();
                system_temp.as_path()
            }
            Some(p) if !p.as_os_str().is_empty() => p,
            _ => Path::new("."),
        };
        // A recognizable name, should anything survive a hard kill.
        let file = tempfile::Builder::new()
            .prefix(TEMP_PREFIX)
            .suffix(suffix)
            .tempfile_in(dir)
            .map_err(|e| UserError(format!("cannot write {}: {e}", target.display())))?;
        let path = file.path().to_path_buf();
        if let Ok(mut pending) = PENDING.lock() {
            pending.push(path.clone());
        }
        Ok(Self {
            file,
            registration: Registration(path),
            behind: None,
            behind_error: None,
        })
    }

    /// Start flushing what has been written so far to disk, on a thread of its own, unless such a flush
    /// is still running: the disk writes then overlap the rest of the work, and [`PendingFile::commit`]'s
    /// final flush waits only for what came after. Its error, if any, is [`PendingFile::commit`]'s.
    pub fn sync_behind(&mut self) {
        if self.behind.as_ref().is_some_and(|h| !h.is_finished()) {
            return;
        }
        self.join_behind();
        // Without a second handle the final flush does it all.
        if let Ok(file) = self.file.as_file().try_clone() {
            self.behind = Some(std::thread::spawn(move || file.sync_data()));
        }
    }

    /// Wait for the flush running behind, keeping its error.
    fn join_behind(&mut self) {
        if let Some(h) = self.behind.take() {
            let result = h
                .join()
                .unwrap_or_else(|_| Err(std::io::Error::other("the flush to disk failed")));
            if let Err(e) = result {
                self.behind_error.get_or_insert(e);
            }
        }
    }

    /// Give it the target's permissions, flush it to disk and rename it over `target`.
    pub fn commit(mut self, target: &Path) -> Result<(), UserError> {
        let err = |e: &dyn std::fmt::Display| {
            UserError(format!("cannot write {}: {e}", target.display()))
        };
        self.join_behind();
        if let Some(e) = self.behind_error.take() {
            return Err(err(&e));
        }
        // A device or pipe (`/dev/null`) is written into, never renamed over.
        if is_device_or_pipe(target) {
            let mut src = std::fs::File::open(self.file.path()).map_err(|e| err(&e))?;
            let mut dst = std::fs::OpenOptions::new()
                .write(true)
                .open(target)
                .map_err(|e| err(&e))?;
            std::io::copy(&mut src, &mut dst).map_err(|e| err(&e))?;
            return Ok(());
        }
        set_output_mode(self.file.as_file(), target)?;
        self.file.as_file().sync_all().map_err(|e| err(&e))?;
        let Self {
            file, registration, ..
        } = self;
        let result = file.persist(target).map(|_| ()).map_err(|e| err(&e.error));
        drop(registration);
        result
    }
}

/// Prefix of the temporary files outputs are written into before they are renamed.
pub const TEMP_PREFIX: &str = ".phugoid-partial-";

/// Write `path` atomically: `fill` writes the content into a temporary file in the same directory, which
/// is renamed over `path` only when `fill` and the flush succeed. On any error no file is left behind.
pub fn write_atomically(
    path: &Path,
    fill: impl FnOnce(&mut dyn Write) -> Result<(), UserError>,
) -> Result<(), UserError> {
    // Not a regular file (`/dev/null`, `/dev/stdout`, a named pipe): write straight into it. Renaming over
    // it would replace the device with a file, and atomicity means nothing for a stream.
    if let Some(file) = open_stream(path)? {
        let mut w = std::io::BufWriter::new(file);
        fill(&mut w)?;
        return w
            .flush()
            .map_err(|e| UserError(format!("cannot write {}: {e}", path.display())));
    }
    write_renamed(path, |w| fill(w))
}

/// `path` opened for writing when it exists and is not a regular file (a device or a named pipe); `None`
/// for a regular or new file; an error for a directory.
fn open_stream(path: &Path) -> Result<Option<std::fs::File>, UserError> {
    let Ok(meta) = std::fs::metadata(path) else {
        return Ok(None);
    };
    if meta.is_dir() {
        return Err(UserError(format!(
            "cannot write {}: it is a directory: expected a file name",
            path.display()
        )));
    }
    if meta.is_file() {
        return Ok(None);
    }
    std::fs::OpenOptions::new()
        .write(true)
        .open(path)
        .map(Some)
        .map_err(|e| UserError(format!("cannot write {}: {e}", path.display())))
}

/// Write `fill`'s content into a temporary file beside `path`, renamed over it when complete.
fn write_renamed(
    path: &Path,
    fill: impl FnOnce(&mut (dyn Write + Send)) -> Result<(), UserError>,
) -> Result<(), UserError> {
    let mut tmp = PendingFile::beside(path, "")?;
    {
        let mut w = std::io::BufWriter::new(SyncBehind {
            pending: &mut tmp,
            since: 0,
        });
        fill(&mut w)?;
        w.flush()
            .map_err(|e| UserError(format!("cannot write {}: {e}", path.display())))?;
    }
    tmp.commit(path)
}

/// Bytes written between two flushes behind the writing ([`SyncBehind`]).
const SYNC_EVERY: usize = 32 << 20;

/// Writes into a pending file, starting a flush to disk behind the writing ([`PendingFile::sync_behind`])
/// every [`SYNC_EVERY`] bytes.
struct SyncBehind<'a> {
    pending: &'a mut PendingFile,
    since: usize,
}

impl Write for SyncBehind<'_> {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        let n = self.pending.file.as_file_mut().write(buf)?;
        self.since += n;
        if self.since >= SYNC_EVERY {
            self.since = 0;
            self.pending.sync_behind();
        }
        Ok(n)
    }

    fn flush(&mut self) -> std::io::Result<()> {
        self.pending.file.as_file_mut().flush()
    }
}

/// Content bigger than this is spooled in a temporary file rather than in memory ([`write_whole`]).
const SPOOL_IN_MEMORY: usize = 16 << 20;

/// Content held back until it is complete: in memory while small, then in an unnamed temporary file of
/// [`std::env::temp_dir`] (removed by the system when closed, even on a hard kill).
struct Spool {
    memory: Vec<u8>,
    file: Option<std::fs::File>,
}

impl Write for Spool {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        if let Some(f) = self.file.as_mut() {
            return f.write(buf);
        }
        if self.memory.len() + buf.len() > SPOOL_IN_MEMORY {
            let mut f = tempfile::tempfile()?;
            f.write_all(&self.memory)?;
            self.memory = Vec::new();
            let n = f.write(buf)?;
            self.file = Some(f);
            return Ok(n);
        }
        self.memory.extend_from_slice(buf);
        Ok(buf.len())
    }

    fn flush(&mut self) -> std::io::Result<()> {
        self.file.as_mut().map_or(Ok(()), Write::flush)
    }
}

impl Spool {
    /// Copy the content into `w`.
    fn copy_into(self, w: &mut dyn Write) -> std::io::Result<()> {
        use std::io::Seek;
        match self.file {
            Some(mut f) => {
                f.rewind()?;
                std::io::copy(&mut f, w)?;
            }
            None => w.write_all(&self.memory)?,
        }
        w.flush()
    }
}

/// Write a table produced piece by piece (`fill` writes it) whole or not at all: a file through a
/// temporary file beside it, renamed when complete ([`write_atomically`]); standard output (no `path`) or a
/// path that is a stream (a pipe, a device) gets nothing until `fill` succeeded, the content being spooled
/// meanwhile (in memory up to 16 MiB, then in an unnamed temporary file of [`std::env::temp_dir`]).
pub fn write_whole(
    path: Option<&Path>,
    fill: impl FnOnce(&mut (dyn Write + Send)) -> Result<(), UserError>,
) -> Result<(), UserError> {
    let stream = match path {
        Some(p) => match open_stream(p)? {
            Some(f) => Some(f),
            None => return write_renamed(p, fill),
        },
        None => None,
    };
    let spool_error = |e: std::io::Error| {
        UserError(format!(
            "cannot write a temporary file in {}: {e}",
            std::env::temp_dir().display()
        ))
    };
    let mut spool = std::io::BufWriter::new(Spool {
        memory: Vec::new(),
        file: None,
    });
    fill(&mut spool)?;
    let spool = spool
        .into_inner()
        .map_err(|e| spool_error(e.into_error()))?;
    match (stream, path) {
        (Some(mut f), Some(p)) => spool
            .copy_into(&mut f)
            .map_err(|e| UserError(format!("cannot write {}: {e}", p.display()))),
        _ => match spool.copy_into(&mut std::io::stdout().lock()) {
            // A closed pipe (`phugoid batch t.csv | head`) ends the output quietly.
            Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
            r => r.map_err(|e| UserError(format!("cannot write to standard output: {e}"))),
        },
    }
}

/// Write a command's table to `path` ([`write_atomically`]) or, without a path, to standard output
/// (buffered, flushed at the end).
pub fn write_to(
    path: Option<&Path>,
    fill: impl FnOnce(&mut dyn Write) -> Result<(), UserError>,
) -> Result<(), UserError> {
    match path {
        Some(path) => write_atomically(path, fill),
        None => {
            let stdout = std::io::stdout();
            let mut w = std::io::BufWriter::new(stdout.lock());
            fill(&mut w)?;
            w.flush()?;
            Ok(())
        }
    }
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

/// Print `text` on standard output. A closed pipe (`phugoid analyze | head -1`) ends the output quietly;
/// any other failure (a full disk, say) is an error naming standard output, never a panic as `print!` gives.
pub fn print_stdout(text: &str) -> Result<(), UserError> {
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        Err(e) => Err(UserError(format!("cannot write to standard output: {e}"))),
    }
}

/// Whether `target` exists and is neither a regular file nor a directory (a device, a pipe, a socket).
fn is_device_or_pipe(target: &Path) -> bool {
    std::fs::metadata(target).is_ok_and(|m| !m.is_file() && !m.is_dir())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[cfg(unix)]
    #[test]
    fn a_device_target_gets_its_temporary_file_in_the_system_temporary_directory() {
        let dev = std::path::Path::new("/dev/null");
        let pending = PendingFile::beside(dev, ".csv").unwrap();
        assert_eq!(
            pending.file.path().parent(),
            Some(std::env::temp_dir().as_path())
        );
    }

    /// Flushes behind the writing, while more is written, leave the committed file whole and in order,
    /// and nothing beside it.
    #[test]
    fn flushes_behind_the_writing_leave_the_whole_file() {
        let dir = tempfile::tempdir().unwrap();
        let target = dir.path().join("t.bin");
        let mut pending = PendingFile::beside(&target, ".bin").unwrap();
        let mut expected = Vec::new();
        for k in 0..50u32 {
            let piece: Vec<u8> = (0..100_000u32).map(|i| (i * 7 + k) as u8).collect();
            pending.file.as_file_mut().write_all(&piece).unwrap();
            expected.extend_from_slice(&piece);
            pending.sync_behind();
        }
        pending.commit(&target).unwrap();
        assert_eq!(std::fs::read(&target).unwrap(), expected);
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
    }

    /// Content past the memory limit moves to the temporary file and comes back whole, in order.
    #[test]
    fn a_spool_gives_back_what_was_written() {
        let mut spool = Spool {
            memory: Vec::new(),
            file: None,
        };
        let piece: Vec<u8> = (0..=255u8).cycle().take(1 << 20).collect();
        let mut expected = Vec::new();
        for k in 0..20u8 {
            let mut p = piece.clone();
            p[0] = k;
            spool.write_all(&p).unwrap();
            expected.extend_from_slice(&p);
            // In memory up to the limit, in the file after.
            assert_eq!(spool.file.is_some(), expected.len() > SPOOL_IN_MEMORY);
        }
        assert!(spool.memory.is_empty());
        let mut back = Vec::new();
        spool.copy_into(&mut back).unwrap();
        assert!(back == expected);

        let mut small = Spool {
            memory: Vec::new(),
            file: None,
        };
        small.write_all(b"a,b\n1,2\n").unwrap();
        let mut back = Vec::new();
        small.copy_into(&mut back).unwrap();
        assert_eq!(back, b"a,b\n1,2\n");
    }
}
