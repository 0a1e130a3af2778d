//! Wall time and the calling thread's CPU time of a run. On a quiet machine they agree; on
//! a loaded one (other processes on the same cores) the wall time of a run grows with the
//! time it waited for a core, while its CPU time does not.

use std::time::Instant;

/// Seconds of both clocks.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Elapsed {
    pub wall: f64,
    pub cpu: f64,
}

impl Elapsed {
    /// Each clock's smaller value (best of two runs).
    #[must_use]
    pub fn min(self, o: Elapsed) -> Elapsed {
        Elapsed {
            wall: self.wall.min(o.wall),
            cpu: self.cpu.min(o.cpu),
        }
    }

    #[must_use]
    pub fn of(self, clock: Clock) -> f64 {
        match clock {
            Clock::Wall => self.wall,
            Clock::Cpu => self.cpu,
        }
    }
}

/// Which clock the comparison ranks and divides by.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Clock {
    Wall,
    Cpu,
}

/// CLOCK_THREAD_CPUTIME_ID [s].
fn thread_cpu() -> f64 {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: a valid clock id and a valid out-pointer.
    unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    ts.tv_sec as f64 + ts.tv_nsec as f64 * 1e-9
}

/// A started measurement.
pub struct Timer {
    wall: Instant,
    cpu: f64,
}

impl Timer {
    #[must_use]
    pub fn start() -> Timer {
        Timer {
            wall: Instant::now(),
            cpu: thread_cpu(),
        }
    }

    #[must_use]
    pub fn elapsed(&self) -> Elapsed {
        Elapsed {
            wall: self.wall.elapsed().as_secs_f64(),
            cpu: thread_cpu() - self.cpu,
        }
    }
}
