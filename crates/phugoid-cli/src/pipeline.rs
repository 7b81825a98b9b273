//! A table written chunk by chunk in four overlapping stages, in order: the chunks come from a source in
//! a thread of its own, each chunk is evaluated while the one before it is encoded (both in the thread
//! pool, side by side; a chunk whose successor has not come yet is encoded at once), and the encoded
//! chunks are appended to the output on the calling thread.
//! `phugoid batch` (rows read, evaluated, encoded as CSV text or a Parquet row group) and `phugoid sweep`
//! (chunks of the grid evaluated by the core, encoded as Parquet row groups or passed to the text
//! writers) both run through [`run`].

use crate::UserError;

/// Chunks waiting between two stages, beyond the one each stage is working on: enough slack that a
/// chunk slower in one stage does not stop the others, few enough that memory stays a handful of
/// chunks.
pub const AHEAD: usize = 1;

/// The stages of a run: what each chunk goes through, in order.
pub struct Stages<Evaluate, Inspect, Encode, Append> {
    /// A chunk from the source into its evaluated form (in the thread pool).
    pub evaluate: Evaluate,
    /// The evaluated chunks in order, before encoding (counting, collecting what the run reports):
    /// `false` leaves the chunk out of the output.
    pub inspect: Inspect,
    /// An evaluated chunk as the output holds it (in the thread pool, beside the next evaluation).
    pub encode: Encode,
    /// Adds an encoded chunk to the output, after the ones before it (on the calling thread).
    pub append: Append,
}

/// Run every chunk of `source` through `stages`. The first error stops the run and is its result: an
/// error of the output first (the evaluation then stops at its next chunk), then one of the source or
/// the evaluation (the output is then not given the chunks after it).
pub fn run<S, V, E, Ev, In, En, Ap>(
    source: impl Iterator<Item = Result<S, UserError>> + Send,
    stages: Stages<Ev, In, En, Ap>,
) -> Result<(), UserError>
where
    S: Send,
    V: Send,
    E: Send,
    Ev: Fn(S) -> Result<V, UserError> + Sync,
    In: FnMut(&mut V) -> bool + Send,
    En: Fn(V) -> Result<E, UserError> + Sync,
    Ap: FnMut(E) -> Result<(), UserError>,
{
    let Stages {
        evaluate,
        mut inspect,
        encode,
        mut append,
    } = stages;
    std::thread::scope(|scope| {
        let (tx, rx) = std::sync::mpsc::sync_channel(AHEAD);
        scope.spawn(move || {
            for next in source {
                let failed = next.is_err();
                // The receiver is gone when the run stopped on an error.
                if tx.send(next).is_err() || failed {
                    return;
                }
            }
        });
        let (to_out, encoded) = std::sync::mpsc::sync_channel::<E>(AHEAD);
        let (evaluate, encode) = (&evaluate, &encode);
        let worker = scope.spawn(move || -> Result<(), UserError> {
            let mut pending: Option<V> = None;
            loop {
                let next = match rx.try_recv() {
                    Ok(next) => Some(next),
                    Err(std::sync::mpsc::TryRecvError::Disconnected) => None,
                    Err(std::sync::mpsc::TryRecvError::Empty) => match pending.take() {
                        None => rx.recv().ok(),
                        // The next chunk is still coming (a source that evaluates as it reads, as the
                        // sweep's does): this one is encoded meanwhile rather than held until it comes,
                        // so that the output gets it a chunk sooner and one chunk fewer is in memory.
                        Some(chunk) => {
                            if to_out.send(encode(chunk)?).is_err() {
                                return Ok(());
                            }
                            continue;
                        }
                    },
                };
                let (done, evaluated) = rayon::join(
                    || pending.take().map(encode).transpose(),
                    || next.map(|s| s.and_then(evaluate)).transpose(),
                );
                // The output is gone when it stopped on an error: that error is the run's.
                if let Some(e) = done? {
                    if to_out.send(e).is_err() {
                        return Ok(());
                    }
                }
                let Some(mut chunk) = evaluated? else {
                    return Ok(());
                };
                if inspect(&mut chunk) {
                    pending = Some(chunk);
                }
            }
        });
        let mut appended = Ok(());
        for e in encoded.iter() {
            appended = append(e);
            if appended.is_err() {
                break;
            }
        }
        // (Dropped here, the receiver stops the worker at its next chunk.)
        drop(encoded);
        let worked = worker
            .join()
            .unwrap_or_else(|_| Err(UserError("internal: the evaluating thread stopped".into())));
        appended?;
        worked
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every chunk reaches the output once, in order, through every stage, whatever the stages' speeds.
    #[test]
    fn chunks_arrive_in_order() {
        let mut seen = Vec::new();
        let mut inspected = Vec::new();
        run(
            (0..200u64).map(Ok),
            Stages {
                evaluate: |k: u64| {
                    // Uneven work: a later chunk often finishes before an earlier one would.
                    std::thread::sleep(std::time::Duration::from_micros((k * 7919) % 300));
                    Ok(k * 3)
                },
                inspect: |v: &mut u64| {
                    inspected.push(*v);
                    v.is_multiple_of(2)
                },
                encode: |v: u64| Ok(format!("{v}")),
                append: |e: String| {
                    seen.push(e);
                    Ok(())
                },
            },
        )
        .unwrap();
        let expected: Vec<String> = (0..200u64)
            .map(|k| k * 3)
            .filter(|v| v.is_multiple_of(2))
            .map(|v| v.to_string())
            .collect();
        assert_eq!(seen, expected);
        assert_eq!(inspected, (0..200u64).map(|k| k * 3).collect::<Vec<_>>());
    }

    /// An error of the output stops the evaluation and is the run's error.
    #[test]
    fn an_output_error_stops_the_run() {
        let evaluated = std::sync::atomic::AtomicUsize::new(0);
        let result = run(
            (0..1_000_000u64).map(Ok),
            Stages {
                evaluate: |k: u64| {
                    evaluated.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                    Ok(k)
                },
                inspect: |_: &mut u64| true,
                encode: |v: u64| Ok(v),
                append: |v: u64| match v {
                    5 => Err(UserError("disk full".into())),
                    _ => Ok(()),
                },
            },
        );
        assert_eq!(result.unwrap_err().0, "disk full");
        // The chunks in flight when the output failed, not the whole source.
        assert!(evaluated.load(std::sync::atomic::Ordering::Relaxed) < 20);
    }

    /// An error of the source or of the evaluation is the run's error; the chunks before it are written.
    #[test]
    fn a_source_or_evaluation_error_is_the_runs() {
        for bad_source in [true, false] {
            let mut seen = Vec::new();
            let source = (0..10u64).map(|k| match (bad_source, k) {
                (true, 4) => Err(UserError("bad read".into())),
                _ => Ok(k),
            });
            let result = run(
                source,
                Stages {
                    evaluate: |k: u64| match (bad_source, k) {
                        (false, 4) => Err(UserError("bad value".into())),
                        _ => Ok(k),
                    },
                    inspect: |_: &mut u64| true,
                    encode: |v: u64| Ok(v),
                    append: |v: u64| {
                        seen.push(v);
                        Ok(())
                    },
                },
            );
            let expected = if bad_source { "bad read" } else { "bad value" };
            assert_eq!(result.unwrap_err().0, expected);
            assert_eq!(seen, vec![0, 1, 2, 3]);
        }
    }
}
