//! Many runs at once: a work-stealing pool (rayon) over a slice of jobs, results in input
//! order, progress reported on the calling thread, cancellable between runs.
//!
//! Generic over the job: `run_batch(&scenarios, threads, Scenario::run, progress)` runs
//! scenarios; a sweep passes its own closure. The calling thread does no simulation work:
//! it polls a counter every [`POLL`] and calls `progress(done, total)` whenever it moved
//! (and once at the end), so a front that must run callbacks on its own thread (Python's
//! GIL, a GUI) can report and cancel. Cancelling (`progress` returning
//! [`ControlFlow::Break`]) lets the runs in progress finish and skips the others, whose
//! results are `None`.
//!
//! Cost: one pool per call (microseconds) and one task per job; memory is the results
//! (the caller decides what a result holds: a recorded trajectory is about 2.7 MB for a
//! 20 s run at 1 kHz, so record nothing it will not report).

use core::ops::ControlFlow;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::time::Duration;

use rayon::prelude::*;

/// How often the calling thread looks at the progress counter.
pub const POLL: Duration = Duration::from_millis(50);

/// The pool could not be started (the system refused the threads).
#[derive(Debug)]
pub struct BatchError(pub String);

impl core::fmt::Display for BatchError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(f, "cannot start the batch's worker threads: {}", self.0)
    }
}

impl std::error::Error for BatchError {}

/// The default number of worker threads: the machine's available parallelism.
pub fn default_threads() -> usize {
    std::thread::available_parallelism().map_or(1, |p| p.get())
}

/// Runs `run` on every job with `threads` workers (at least 1, at most one per job) and
/// returns the results in input order; `None` for jobs skipped after a cancel (module
/// docs). A panic in a job is resumed on the calling thread.
pub fn run_batch<T, R, F, P>(
    jobs: &[T],
    threads: usize,
    run: F,
    mut progress: P,
) -> Result<Vec<Option<R>>, BatchError>
where
    T: Sync,
    R: Send,
    F: Fn(&T) -> R + Sync,
    P: FnMut(usize, usize) -> ControlFlow<()>,
{
    let mut last = usize::MAX;
    run_batch_polling(
        jobs,
        threads,
        |job, _| run(job),
        |d, n| {
            if d == last {
                return ControlFlow::Continue(());
            }
            last = d;
            progress(d, n)
        },
    )
}

/// [`run_batch`] for jobs that can stop early: `run` also gets the batch's cancel flag
/// (e.g. for [`crate::sim::simulator::Simulator::run_cancellable`]), and `poll(done,
/// total)` is called every [`POLL`] whether or not a job finished (and once at the end),
/// so that a front can check for Ctrl-C at that rate. `poll` returning
/// [`ControlFlow::Break`] sets the flag: the runs in progress see it within their poll
/// interval and the others are skipped (`None`; what a cancelled run returns is
/// `run`'s business).
pub fn run_batch_polling<T, R, F, P>(
    jobs: &[T],
    threads: usize,
    run: F,
    mut poll: P,
) -> Result<Vec<Option<R>>, BatchError>
where
    T: Sync,
    R: Send,
    F: Fn(&T, &AtomicBool) -> R + Sync,
    P: FnMut(usize, usize) -> ControlFlow<()>,
{
    let n = jobs.len();
    let threads = threads.clamp(1, n.max(1));
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .thread_name(|i| format!("pyfuzzy-batch-{i}"))
        .build()
        .map_err(|e| BatchError(e.to_string()))?;
    let done = AtomicUsize::new(0);
    let cancel = AtomicBool::new(false);
    let work = || {
        pool.install(|| {
            jobs.par_iter()
                .with_max_len(1)
                .map(|job| {
                    if cancel.load(Ordering::Relaxed) {
                        return None;
                    }
                    let r = run(job, &cancel);
                    done.fetch_add(1, Ordering::Release);
                    Some(r)
                })
                .collect::<Vec<_>>()
        })
    };
    let out = std::thread::scope(|s| {
        let worker = s.spawn(work);
        loop {
            let finished = worker.is_finished();
            let d = done.load(Ordering::Acquire);
            if poll(d, n).is_break() {
                cancel.store(true, Ordering::Relaxed);
            }
            if finished {
                break;
            }
            std::thread::sleep(POLL);
        }
        worker.join()
    });
    out.map_err(|p| std::panic::resume_unwind(p))
}

/// One line of a text progress bar, `[#####-----] 5/10` (`width` cells), for fronts that
/// draw one.
pub fn progress_bar(done: usize, total: usize, width: usize) -> String {
    let filled = (done.min(total) * width)
        .checked_div(total)
        .unwrap_or(width);
    format!(
        "[{}{}] {done}/{total}",
        "#".repeat(filled),
        "-".repeat(width - filled)
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn results_come_back_in_input_order_on_any_thread_count() {
        let jobs: Vec<u64> = (0..200).collect();
        for threads in [1, 2, 7] {
            let out =
                run_batch(&jobs, threads, |&j| j * j, |_, _| ControlFlow::Continue(())).unwrap();
            let want: Vec<Option<u64>> = jobs.iter().map(|&j| Some(j * j)).collect();
            assert_eq!(out, want, "{threads} threads");
        }
    }

    #[test]
    fn progress_ends_at_the_total_and_never_goes_back() {
        let jobs = vec![(); 50];
        let mut seen = Vec::new();
        run_batch(
            &jobs,
            2,
            |_| std::thread::sleep(Duration::from_millis(2)),
            |d, n| {
                seen.push((d, n));
                ControlFlow::Continue(())
            },
        )
        .unwrap();
        assert_eq!(seen.last(), Some(&(50, 50)));
        assert!(seen.windows(2).all(|w| w[0].0 < w[1].0), "{seen:?}");
    }

    #[test]
    fn a_cancel_skips_the_runs_not_started() {
        let jobs = vec![(); 400];
        let out = run_batch(
            &jobs,
            1,
            |_| std::thread::sleep(Duration::from_millis(1)),
            |_, _| ControlFlow::Break(()),
        )
        .unwrap();
        let skipped = out.iter().filter(|r| r.is_none()).count();
        assert!(skipped > 300, "{skipped} skipped");
    }

    #[test]
    fn a_cancel_reaches_the_runs_in_progress() {
        // Issue 17 item 7: jobs that would run for a minute stop within a poll or two.
        let jobs = vec![(); 4];
        let t = std::time::Instant::now();
        let mut polls = 0;
        let out = run_batch_polling(
            &jobs,
            2,
            |_, cancel| {
                let end = std::time::Instant::now() + Duration::from_secs(60);
                while std::time::Instant::now() < end && !cancel.load(Ordering::Relaxed) {
                    std::thread::sleep(Duration::from_millis(1));
                }
            },
            |_, _| {
                polls += 1;
                if polls >= 2 {
                    ControlFlow::Break(())
                } else {
                    ControlFlow::Continue(())
                }
            },
        )
        .unwrap();
        assert!(t.elapsed() < Duration::from_secs(5), "{:?}", t.elapsed());
        assert!(out.iter().filter(|r| r.is_none()).count() >= 2);
    }

    #[test]
    fn an_empty_batch_reports_zero_of_zero() {
        let mut seen = Vec::new();
        let out = run_batch(
            &[] as &[u8],
            4,
            |_| 0,
            |d, n| {
                seen.push((d, n));
                ControlFlow::Continue(())
            },
        )
        .unwrap();
        assert!(out.is_empty());
        assert_eq!(seen, vec![(0, 0)]);
    }

    #[test]
    fn the_bar_is_full_at_the_end_and_empty_at_the_start() {
        assert_eq!(progress_bar(0, 4, 4), "[----] 0/4");
        assert_eq!(progress_bar(4, 4, 4), "[####] 4/4");
        assert_eq!(progress_bar(0, 0, 3), "[###] 0/0");
    }
}
