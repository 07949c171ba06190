//! The sweep on several threads ([`super::run_threads_beside`]): a queue of
//! whole modes and independent tasks that each thread takes from as it
//! becomes free, and `PKFLUTTER_THREAD_REPORT`. Not built for wasm32 (no
//! threads).

use super::cpu_time::thread_cpu_ns;
use super::curves::{Failure, ModeCurve, Sweep};
use super::follow::Follower;
use super::step::{first_roots, run_mode, step_all};
use crate::aero::FlutterSystem;
use crate::solver::PointSolver;

/// A mode's curve and failures from the speeds a thread ran it over.
type ModeRun = (usize, ModeCurve, Vec<Failure>);

/// The work of [`on_threads`], taken by each thread as it becomes free: the
/// tasks from the start, the modes once the first speeds are done (then
/// the modes first and the tasks after them, so that the small pieces come
/// last).
struct Queue<'a, T> {
    sys: &'a FlutterSystem,
    speeds: &'a [f64],
    tasks: usize,
    task: &'a (dyn Fn(usize) -> T + Sync),
    next_task: std::sync::atomic::AtomicUsize,
    next_mode: std::sync::atomic::AtomicUsize,
    /// Set by the calling thread after the first speeds.
    modes: std::sync::OnceLock<Modes>,
    /// Wakes the threads waiting for `modes`.
    set: (std::sync::Mutex<()>, std::sync::Condvar),
    /// With `PKFLUTTER_THREAD_REPORT` set: when the queue was made, and
    /// what each thread did ([`report`]).
    report: Option<(std::time::Instant, std::sync::Mutex<Vec<String>>)>,
}

/// The modes to run after the first speeds.
struct Modes {
    /// Index of the first speed left.
    from: usize,
    /// Each mode's curve up to `from`; empty when no mode is handed out
    /// (no speeds left, a solver that does not fork, or a panic).
    curves: Vec<ModeCurve>,
    /// One fork of the solver for each thread but the calling one.
    forks: std::sync::Mutex<Vec<Box<dyn PointSolver + Send>>>,
}

/// What one thread took: the modes it ran, the tasks' results with their
/// indices, and its fork of the solver (to take the modes' states back).
type Taken<T> = (
    Vec<ModeRun>,
    Vec<(usize, T)>,
    Option<Box<dyn PointSolver + Send>>,
);

impl<T> Queue<'_, T> {
    fn take_task(&self) -> Option<usize> {
        let i = self
            .next_task
            .fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        (i < self.tasks).then_some(i)
    }

    /// Hand out the modes (`curves` empty: none) and wake the threads.
    fn set_modes(
        &self,
        from: usize,
        curves: Vec<ModeCurve>,
        forks: Vec<Box<dyn PointSolver + Send>>,
    ) {
        let _ = self.modes.set(Modes {
            from,
            curves,
            forks: std::sync::Mutex::new(forks),
        });
        let _guard = self.set.0.lock().unwrap_or_else(|e| e.into_inner());
        self.set.1.notify_all();
    }

    /// Take work until none is left. `own` is the calling thread's solver;
    /// another thread takes a fork when it takes its first mode.
    fn work(&self, own: Option<&mut dyn PointSolver>) -> Taken<T> {
        let start = self
            .report
            .as_ref()
            .map(|_| (std::time::Instant::now(), thread_cpu_ns()));
        let calling = own.is_some();
        let taken = self.take_all(own);
        if let (Some((t0, log)), Some((t, cpu))) = (&self.report, start) {
            let ms = |d: std::time::Duration| d.as_secs_f64() * 1e3;
            let line = format!(
                "{} thread: from {:.2} to {:.2} ms, CPU {}, modes {:?}, tasks {:?}",
                if calling { "calling" } else { "other" },
                ms(t - *t0),
                ms(t0.elapsed()),
                cpu.zip(thread_cpu_ns())
                    .map_or("unknown".into(), |(a, b)| format!(
                        "{:.2} ms",
                        (b - a) as f64 * 1e-6
                    )),
                taken.0.iter().map(|r| r.0).collect::<Vec<_>>(),
                taken.1.iter().map(|r| r.0).collect::<Vec<_>>(),
            );
            log.lock().unwrap_or_else(|e| e.into_inner()).push(line);
        }
        taken
    }

    fn take_all(&self, mut own: Option<&mut dyn PointSolver>) -> Taken<T> {
        let (mut runs, mut done, mut fork) = (Vec::new(), Vec::new(), None);
        loop {
            let Some(modes) = self.modes.get() else {
                if let Some(i) = self.take_task() {
                    done.push((i, (self.task)(i)));
                    continue;
                }
                let mut guard = self.set.0.lock().unwrap_or_else(|e| e.into_inner());
                while self.modes.get().is_none() {
                    guard = self.set.1.wait(guard).unwrap_or_else(|e| e.into_inner());
                }
                continue;
            };
            let mode = self
                .next_mode
                .fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            if mode < modes.curves.len() {
                let s: &mut dyn PointSolver = match own.as_deref_mut() {
                    Some(s) => s,
                    None => {
                        let mut forks = modes.forks.lock().unwrap_or_else(|e| e.into_inner());
                        let f =
                            fork.get_or_insert_with(|| forks.pop().expect("one fork per thread"));
                        drop(forks);
                        f.as_mut()
                    }
                };
                let mut c = modes.curves[mode].clone();
                let mut failures = Vec::new();
                run_mode(
                    self.sys,
                    self.speeds,
                    modes.from,
                    mode,
                    s,
                    &mut c,
                    &mut failures,
                );
                runs.push((mode, c, failures));
            } else if let Some(i) = self.take_task() {
                done.push((i, (self.task)(i)));
            } else {
                return (runs, done, fork);
            }
        }
    }
}

/// Hands out no modes if the calling thread unwinds before it hands them
/// out, so that the other threads finish and the panic reaches the caller.
struct SetOnUnwind<'q, 'a, T>(&'q Queue<'a, T>);

impl<T> Drop for SetOnUnwind<'_, '_, T> {
    fn drop(&mut self) {
        if self.0.modes.get().is_none() {
            self.0.set_modes(0, Vec::new(), Vec::new());
        }
    }
}

/// The sweep and the tasks on `workers` threads, the calling one included.
/// The other threads start at once and take tasks while the calling thread
/// steps the first speeds ([`first_roots`]; the second core is awake when
/// the modes are handed out); then each thread takes whole modes, with one
/// fork of the solver per thread besides the calling one's, and the tasks
/// left after them. A solver that does not fork sweeps on the calling
/// thread, speed by speed, while the other threads take the tasks. The
/// tasks' results in their order.
pub(super) fn on_threads<T: Send>(
    sys: &FlutterSystem,
    speeds: &[f64],
    solver: &mut dyn PointSolver,
    workers: usize,
    tasks: usize,
    task: &(dyn Fn(usize) -> T + Sync),
    sweep: &mut Sweep,
) -> Vec<T> {
    let queue = Queue {
        sys,
        speeds,
        tasks,
        task,
        next_task: std::sync::atomic::AtomicUsize::new(0),
        next_mode: std::sync::atomic::AtomicUsize::new(0),
        modes: std::sync::OnceLock::new(),
        set: Default::default(),
        report: std::env::var_os("PKFLUTTER_THREAD_REPORT")
            .map(|_| (std::time::Instant::now(), Default::default())),
    };
    let (mine, theirs, from) = std::thread::scope(|scope| {
        let queue = &queue;
        let handles: Vec<_> = (1..workers)
            .map(|_| scope.spawn(move || queue.work(None)))
            .collect();
        let unwind = SetOnUnwind(queue);
        let mut follower = Follower::default();
        let from = first_roots(sys, speeds, solver, sweep, &mut follower);
        if let Some((t0, log)) = &queue.report {
            let at = t0.elapsed().as_secs_f64() * 1e3;
            let line = format!("first speeds ({from}) done at {at:.2} ms");
            log.lock().unwrap_or_else(|e| e.into_inner()).push(line);
        }
        let forks: Option<Vec<_>> = if from < speeds.len() {
            (1..workers).map(|_| solver.fork()).collect()
        } else {
            None
        };
        let mine = match forks {
            Some(forks) => {
                queue.set_modes(from, std::mem::take(&mut sweep.curves), forks);
                queue.work(Some(&mut *solver))
            }
            None => {
                queue.set_modes(from, Vec::new(), Vec::new());
                for k in from..speeds.len() {
                    step_all(sys, speeds, k, solver, sweep, &mut follower);
                }
                queue.work(None)
            }
        };
        drop(unwind);
        let theirs: Vec<_> = handles
            .into_iter()
            .map(|h| h.join().unwrap_or_else(|e| std::panic::resume_unwind(e)))
            .collect();
        (mine, theirs, from)
    });
    if let Some((_, log)) = queue.report {
        report(workers, log.into_inner().unwrap_or_else(|e| e.into_inner()));
    }
    if let Some(modes) = queue.modes.into_inner().filter(|m| !m.curves.is_empty()) {
        sweep.curves = modes.curves;
    }
    let mut results: Vec<Option<T>> = (0..tasks).map(|_| None).collect();
    let mut later = Vec::new();
    for (runs, done, fork) in std::iter::once(mine).chain(theirs) {
        for (i, r) in done {
            results[i] = Some(r);
        }
        if let Some(mut fork) = fork {
            for (mode, ..) in &runs {
                if let Some(state) = fork.take_mode(*mode) {
                    solver.put_mode(*mode, state);
                }
            }
        }
        for (mode, c, failures) in runs {
            sweep.curves[mode] = c;
            later.extend(
                failures
                    .into_iter()
                    .map(|f| (speed_index(speeds, from, f.velocity), f)),
            );
        }
    }
    // the one-thread order: by speed, then by mode
    later.sort_by_key(|(k, f)| (*k, f.mode));
    sweep.failures.extend(later.into_iter().map(|(_, f)| f));
    results
        .into_iter()
        .map(|r| r.expect("every task was taken"))
        .collect()
}

/// `PKFLUTTER_THREAD_REPORT` (any value): what each thread of a threaded
/// sweep did, on standard error (to see on a given machine how the work was
/// shared and when each thread ran; the results do not change).
fn report(workers: usize, lines: Vec<String>) {
    let mut text = format!("pkflutter: sweep on {workers} threads\n");
    for line in lines {
        text.push_str("  ");
        text.push_str(&line);
        text.push('\n');
    }
    eprint!("{text}");
}

/// Index of speed `u` in `speeds` (from `from` on, where it was taken).
fn speed_index(speeds: &[f64], from: usize, u: f64) -> usize {
    from + speeds[from..].iter().position(|&s| s == u).unwrap_or(0)
}
