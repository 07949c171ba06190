//! The wind-speed sweep (Namini et al. 1992, steps 3-15).

use super::{PointFailure, PointSolver};
use crate::aero::FlutterSystem;
use num_complex::Complex64;

/// Converged roots of one mode along the sweep (failed points are left out).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ModeCurve {
    /// Wind speeds in m/s.
    pub velocity: Vec<f64>,
    /// Roots p = K(δ + i) at those speeds.
    pub p: Vec<Complex64>,
    /// Index into the speed list of each converged point.
    pub index: Vec<usize>,
}

/// A point where a mode did not converge.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Failure {
    pub mode: usize,
    pub velocity: f64,
    pub reason: PointFailure,
}

/// Result of a sweep.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Sweep {
    pub curves: Vec<ModeCurve>,
    pub failures: Vec<Failure>,
}

/// Starting values at the lowest speed (eqs. 22-23): p1 = S(−0.015 + i),
/// p2 = iS with S = ωᵢB/U the mode's Strouhal number.
pub fn initial_guesses(sys: &FlutterSystem, mode: usize, u: f64) -> (Complex64, Complex64) {
    let s = sys.modes[mode].omega() * sys.b / u;
    (Complex64::new(-0.015 * s, s), Complex64::new(0.0, s))
}

/// Other starting values at the lowest speed, tried when those of eqs. 22-23
/// converge to a root that another mode already holds (equal natural
/// frequencies): the Strouhal number shifted by a few per cent and other
/// damping levels.
pub fn alternative_guesses(
    sys: &FlutterSystem,
    mode: usize,
    u: f64,
) -> impl Iterator<Item = (Complex64, Complex64)> {
    let s = sys.modes[mode].omega() * sys.b / u;
    [
        (1.03, -0.015),
        (0.97, -0.015),
        (1.0, -0.2),
        (1.0, 0.1),
        (1.1, -0.05),
        (0.9, -0.05),
        (1.25, -0.015),
        (0.8, -0.015),
    ]
    .into_iter()
    .map(move |(f, d)| {
        let p1 = Complex64::new(d * s * f, s * f);
        (p1, Complex64::new(0.0, s * f * 1.01))
    })
}

/// Starting values at the next speed by prorating (eqs. 20-21):
/// p1 = p_c·U_cur/U_next, p2 = 1.01·p1.
pub fn prorated_guesses(p_c: Complex64, u_cur: f64, u_next: f64) -> (Complex64, Complex64) {
    let p1 = p_c * (u_cur / u_next);
    (p1, p1 * 1.01)
}

/// Starting values at the next speed from the last n ≥ 2 converged points
/// (u, p) of a mode, oldest first: q = p·U (= B(ωδ + iω), which prorating
/// holds constant) extrapolated in U by the polynomial through them (a line
/// through two, a cubic through four) gives the first guess; the prorated
/// value of eq. 20 is the second. The first lies O(ΔUⁿ) from the root, so
/// the iteration needs fewer steps than from the prorated pair. When the two
/// coincide (q does not change with U) the second is 1.01 times the first,
/// as in eq. 21.
pub fn extrapolated_guesses(points: &[(f64, Complex64)], u_next: f64) -> (Complex64, Complex64) {
    let (u_last, p_last) = points[points.len() - 1];
    // Lagrange form: q(u_next) = Σ q_i Π_{j≠i} (u_next − u_j)/(u_i − u_j)
    let mut q = Complex64::new(0.0, 0.0);
    for (i, &(ui, pi)) in points.iter().enumerate() {
        let mut w = 1.0;
        for (j, &(uj, _)) in points.iter().enumerate() {
            if j != i {
                w *= (u_next - uj) / (ui - uj);
            }
        }
        q += pi * ui * w;
    }
    let g1 = q / u_next;
    let g2 = p_last * (u_last / u_next);
    if !g1.is_finite() || g1.im <= 0.0 {
        return prorated_guesses(p_last, u_last, u_next);
    }
    if (g2 - g1).norm() <= 1e-9 * g1.norm() {
        return (g1, g1 * 1.01);
    }
    (g1, g2)
}

/// Speeds from `u_min` to `u_max` by `u_step`, the last one being `u_max`
/// when the step does not divide the range.
pub fn speeds(u_min: f64, u_max: f64, u_step: f64) -> Vec<f64> {
    let n = ((u_max - u_min) / u_step + 1e-9).floor() as usize;
    let mut v: Vec<f64> = (0..=n).map(|i| u_min + i as f64 * u_step).collect();
    if let Some(&last) = v.last() {
        if u_max - last > 1e-9 * u_max.abs().max(1.0) {
            v.push(u_max);
        }
    }
    v
}

/// How many converged points at consecutive speeds the next starting value
/// is extrapolated from: a cubic through four. Determinant evaluations in
/// benchmark (b) with 2, 3, 4, 5, 6 points: 20 871, 16 286, 13 736, 13 652,
/// 14 508 (higher degrees amplify the roots' own round-off).
const EXTRAPOLATION_POINTS: usize = 4;

/// Run every mode across `speeds` (steps 4-15) on one thread. After a
/// failed point a mode restarts from its last converged root, prorated.
pub fn run(sys: &FlutterSystem, speeds: &[f64], solver: &mut dyn PointSolver) -> Sweep {
    run_threads(sys, speeds, solver, 1)
}

/// [`run`] on up to `threads` threads, with the same result bit for bit
/// ([`run_threads_beside`] with no other work).
pub fn run_threads(
    sys: &FlutterSystem,
    speeds: &[f64],
    solver: &mut dyn PointSolver,
    threads: usize,
) -> Sweep {
    run_threads_beside(sys, speeds, solver, threads, 0, &|_| ()).0
}

/// [`run`] on up to `threads` threads, with the same result bit for bit,
/// and beside it `tasks` independent pieces of work: `task(0)`, …,
/// `task(tasks - 1)` (in the analysis, Scanlan's criterion per mode), their
/// results in that order.
///
/// The modes are independent of one another once each holds a root: the
/// starting values of a mode come from its own curve (eqs. 20-23) and a
/// solver that forks ([`PointSolver::fork`]) keeps its memory per mode. Only
/// the first roots are shared out between modes ([`separate_first_roots`]).
/// So the speeds are stepped for all modes together until every mode holds
/// a root (usually the first speed alone); then each thread takes whole
/// modes, one after the other, and runs each across the remaining speeds
/// with its own fork of the solver; once every mode is taken the threads
/// take the tasks, one by one (small pieces last, so that the threads end
/// together). The modes' states go back to `solver` and the failures are
/// listed in the one-thread order (speed, then mode). A solver that does not
/// fork runs speed by speed on the calling thread while the other threads
/// take the tasks. `threads` ≤ 1 and wasm32 (no threads) run everything on
/// the calling thread, the tasks after the sweep.
pub fn run_threads_beside<T: Send>(
    sys: &FlutterSystem,
    speeds: &[f64],
    solver: &mut dyn PointSolver,
    threads: usize,
    tasks: usize,
    task: &(dyn Fn(usize) -> T + Sync),
) -> (Sweep, Vec<T>) {
    let m = sys.m();
    let mut sweep = Sweep {
        curves: vec![ModeCurve::default(); m],
        failures: Vec::new(),
    };
    #[cfg(not(target_arch = "wasm32"))]
    {
        let workers = threads.min(m + tasks);
        if workers > 1 {
            let done = on_threads(sys, speeds, solver, workers, tasks, task, &mut sweep);
            return (sweep, done);
        }
    }
    #[cfg(target_arch = "wasm32")]
    let _ = threads; // no threads in wasm32-unknown-unknown
    let from = first_roots(sys, speeds, solver, &mut sweep);
    for k in from..speeds.len() {
        step_all(sys, speeds, k, solver, &mut sweep);
    }
    (sweep, (0..tasks).map(task).collect())
}

/// The speeds stepped for all modes together until every mode holds a root
/// (usually the first speed alone); the index of the next speed.
fn first_roots(
    sys: &FlutterSystem,
    speeds: &[f64],
    solver: &mut dyn PointSolver,
    sweep: &mut Sweep,
) -> usize {
    let mut k = 0;
    while k < speeds.len() && sweep.curves.iter().any(|c| c.p.is_empty()) {
        step_all(sys, speeds, k, solver, sweep);
        k += 1;
    }
    k
}

/// One speed (index `k`) for every mode, the first roots shared out.
fn step_all(
    sys: &FlutterSystem,
    speeds: &[f64],
    k: usize,
    solver: &mut dyn PointSolver,
    sweep: &mut Sweep,
) {
    let (m, u) = (sys.m(), speeds[k]);
    let mut results = Vec::with_capacity(m);
    let mut starts = Vec::with_capacity(m);
    for mode in 0..m {
        let (p1, p2) = starting_values(sys, &sweep.curves[mode], mode, k, u);
        starts.push((p1, p2));
        results.push(solver.solve(sys, u, mode, p1, p2));
    }
    separate_first_roots(sys, u, solver, &sweep.curves, &starts, &mut results);
    for (mode, result) in results.into_iter().enumerate() {
        record(
            solver,
            mode,
            k,
            u,
            result,
            &mut sweep.curves[mode],
            &mut sweep.failures,
        );
    }
}

/// Starting values for `mode` at speed index `k` from its curve so far.
fn starting_values(
    sys: &FlutterSystem,
    c: &ModeCurve,
    mode: usize,
    k: usize,
    u: f64,
) -> (Complex64, Complex64) {
    let n = c.p.len();
    // converged points at the speeds just before this one
    let run = (1..=n.min(EXTRAPOLATION_POINTS))
        .take_while(|&j| c.index[n - j] + j == k)
        .count();
    if run >= 2 {
        // a fixed buffer: this runs for every mode at every speed
        let mut points = [(0.0, Complex64::new(0.0, 0.0)); EXTRAPOLATION_POINTS];
        for (slot, j) in points.iter_mut().zip(n - run..n) {
            *slot = (c.velocity[j], c.p[j]);
        }
        extrapolated_guesses(&points[..run], u)
    } else if n >= 1 {
        prorated_guesses(c.p[n - 1], c.velocity[n - 1], u)
    } else {
        initial_guesses(sys, mode, u)
    }
}

/// The outcome of one point: on the mode's curve, or a failure.
fn record(
    solver: &mut dyn PointSolver,
    mode: usize,
    k: usize,
    u: f64,
    result: Result<Complex64, PointFailure>,
    c: &mut ModeCurve,
    failures: &mut Vec<Failure>,
) {
    match result {
        Ok(p) => {
            solver.keep(mode, u, p);
            c.velocity.push(u);
            c.p.push(p);
            c.index.push(k);
        }
        Err(reason) => failures.push(Failure {
            mode,
            velocity: u,
            reason,
        }),
    }
}

#[cfg(not(target_arch = "wasm32"))]
/// One mode (which holds a root) across the speeds from index `from` on.
fn run_mode(
    sys: &FlutterSystem,
    speeds: &[f64],
    from: usize,
    mode: usize,
    solver: &mut dyn PointSolver,
    c: &mut ModeCurve,
    failures: &mut Vec<Failure>,
) {
    for (k, &u) in speeds.iter().enumerate().skip(from) {
        let (p1, p2) = starting_values(sys, c, mode, k, u);
        let result = solver.solve(sys, u, mode, p1, p2);
        record(solver, mode, k, u, result, c, failures);
    }
}

#[cfg(not(target_arch = "wasm32"))]
/// A mode's curve and failures from the speeds a thread ran it over.
type ModeRun = (usize, ModeCurve, Vec<Failure>);

#[cfg(not(target_arch = "wasm32"))]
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

#[cfg(not(target_arch = "wasm32"))]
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

#[cfg(not(target_arch = "wasm32"))]
/// What one thread took: the modes it ran, the tasks' results with their
/// indices, and its fork of the solver (to take the modes' states back).
type Taken<T> = (
    Vec<ModeRun>,
    Vec<(usize, T)>,
    Option<Box<dyn PointSolver + Send>>,
);

#[cfg(not(target_arch = "wasm32"))]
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
            .map(|_| (std::time::Instant::now(), cpu_ns()));
        let calling = own.is_some();
        let taken = self.take_all(own);
        if let (Some((t0, log)), Some((t, cpu))) = (&self.report, start) {
            let ms = |d: std::time::Duration| d.as_secs_f64() * 1e3;
            let line = format!(
                "{} thread: from {:.2} to {:.2} ms, CPU {}, modes {:?}, tasks {:?}",
                if calling { "calling" } else { "other" },
                ms(t - *t0),
                ms(t0.elapsed()),
                cpu.zip(cpu_ns()).map_or("unknown".into(), |(a, b)| format!(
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

#[cfg(not(target_arch = "wasm32"))]
/// Hands out no modes if the calling thread unwinds before it hands them
/// out, so that the other threads finish and the panic reaches the caller.
struct SetOnUnwind<'q, 'a, T>(&'q Queue<'a, T>);

#[cfg(not(target_arch = "wasm32"))]
impl<T> Drop for SetOnUnwind<'_, '_, T> {
    fn drop(&mut self) {
        if self.0.modes.get().is_none() {
            self.0.set_modes(0, Vec::new(), Vec::new());
        }
    }
}

#[cfg(not(target_arch = "wasm32"))]
/// The sweep and the tasks on `workers` threads, the calling one included.
/// The other threads start at once and take tasks while the calling thread
/// steps the first speeds ([`first_roots`]; the second core is awake when
/// the modes are handed out); then each thread takes whole modes, with one
/// fork of the solver per thread besides the calling one's, and the tasks
/// left after them. A solver that does not fork sweeps on the calling
/// thread, speed by speed, while the other threads take the tasks. The
/// tasks' results in their order.
fn on_threads<T: Send>(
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
        let from = first_roots(sys, speeds, solver, sweep);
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
                    step_all(sys, speeds, k, solver, sweep);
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

#[cfg(not(target_arch = "wasm32"))]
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

#[cfg(not(target_arch = "wasm32"))]
/// CPU time of this thread so far (ns), where Linux reports it
/// (`/proc/thread-self/schedstat`).
fn cpu_ns() -> Option<u64> {
    let s = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    s.split_whitespace().next()?.parse().ok()
}

#[cfg(not(target_arch = "wasm32"))]
/// Index of speed `u` in `speeds` (from `from` on, where it was taken).
fn speed_index(speeds: &[f64], from: usize, u: f64) -> usize {
    from + speeds[from..].iter().position(|&s| s == u).unwrap_or(0)
}

/// Two modes with (nearly) equal natural frequencies start from the same
/// guesses (eqs. 22-23) and may land on the same root. Among modes at their
/// first point, the one whose natural frequency is nearer the root's keeps it
/// (a mode already on its curve always does), so that the outcome does not
/// depend on the order of the modes; the others look for another root from
/// [`alternative_guesses`], and keep the shared one if there is none.
fn separate_first_roots(
    sys: &FlutterSystem,
    u: f64,
    solver: &mut dyn PointSolver,
    curves: &[ModeCurve],
    starts: &[(Complex64, Complex64)],
    results: &mut [Result<Complex64, PointFailure>],
) {
    let m = results.len();
    let same = |a: Complex64, b: Complex64| (a - b).norm() <= 1e-6 * a.norm();
    for mode in 0..m {
        if !curves[mode].p.is_empty() {
            continue;
        }
        let Ok(p) = results[mode] else { continue };
        let w = p.im * u / sys.b;
        let dist = |i: usize| (w - sys.modes[i].omega()).abs();
        let loses = (0..m).any(|j| {
            j != mode
                && matches!(results[j], Ok(q) if same(p, q))
                && (!curves[j].p.is_empty()
                    || dist(j) < dist(mode)
                    || (dist(j) == dist(mode) && j < mode))
        });
        if !loses {
            continue;
        }
        let mut found = None;
        for (g1, g2) in alternative_guesses(sys, mode, u) {
            if let Ok(q) = solver.solve(sys, u, mode, g1, g2) {
                let taken = (0..m).any(|j| j != mode && matches!(results[j], Ok(x) if same(q, x)));
                if !taken {
                    found = Some(q);
                    break;
                }
            }
        }
        match found {
            Some(q) => results[mode] = Ok(q),
            None => {
                // solve again from the usual start so that a solver with a
                // memory (the eigen solver's shapes) keeps that root's
                let (p1, p2) = starts[mode];
                results[mode] = solver.solve(sys, u, mode, p1, p2);
            }
        }
    }
}
