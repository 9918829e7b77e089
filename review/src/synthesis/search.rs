//! The two searches over the space: argmin's particle swarm for the whole box, then a
//! coordinate pattern search from the best points for the last digits. Both minimise the
//! screening score ([`super::merit`]) of the decoded design; every evaluation is kept in an
//! archive, from which the candidates for the full review are taken.

use std::sync::Mutex;

use argmin::core::{CostFunction, Error as ArgminError, Executor};
use argmin::solver::particleswarm::ParticleSwarm;
use rand_xoshiro::Xoshiro256PlusPlus;
use rand_xoshiro::rand_core::SeedableRng;
use rayon::prelude::*;

use super::merit::Merit;
use super::space::{Dim, Space};

/// One evaluated point.
#[derive(Debug, Clone)]
pub struct Point {
    /// Its coordinates.
    pub x: Vec<f64>,
    /// Its standing in the screening review.
    pub merit: Merit,
}

/// What the searches call to evaluate a point: the screening merit of the decoded design.
/// `incumbent` is the lightest complete screened pass known before the batch; a design no
/// lighter may skip the costly analyses (it cannot win).
pub trait Screen: Sync {
    /// The merit at `x`.
    fn merit(&self, x: &[f64], incumbent: f64) -> Merit;
}

/// The evaluations so far. Points are screened in batches (a swarm iteration, a pattern-search
/// poll) in parallel; the incumbent changes only between batches and the points are archived in
/// batch order, so a seeded search gives the same result on any number of threads.
pub struct Archive<'a> {
    screen: &'a dyn Screen,
    reference: f64,
    points: Mutex<Vec<Point>>,
    incumbent: Mutex<f64>,
    progress: &'a (dyn Fn(usize, &Point) + Sync),
}

impl<'a> Archive<'a> {
    /// An empty archive; `progress(evaluations, best)` after every batch.
    pub fn new(
        screen: &'a dyn Screen,
        reference: f64,
        progress: &'a (dyn Fn(usize, &Point) + Sync),
    ) -> Self {
        Archive {
            screen,
            reference,
            points: Mutex::new(Vec::new()),
            incumbent: Mutex::new(f64::INFINITY),
            progress,
        }
    }

    /// The scores of `xs`, screened in parallel and archived.
    pub fn scores<P: std::borrow::Borrow<Vec<f64>> + Sync>(&self, xs: &[P]) -> Vec<f64> {
        let incumbent = *self.incumbent.lock().unwrap_or_else(|e| e.into_inner());
        let merits: Vec<Merit> =
            xs.par_iter().map(|x| self.screen.merit(x.borrow(), incumbent)).collect();
        let mut points = self.points.lock().unwrap_or_else(|e| e.into_inner());
        let mut best = incumbent;
        for (x, m) in xs.iter().zip(&merits) {
            if m.fails == 0 && m.complete {
                best = best.min(m.objective);
            }
            points.push(Point { x: x.borrow().clone(), merit: *m });
        }
        *self.incumbent.lock().unwrap_or_else(|e| e.into_inner()) = best;
        if let Some(b) = best_of(&points, self.reference) {
            (self.progress)(points.len(), b);
        }
        merits.iter().map(|m| m.score(self.reference)).collect()
    }

    /// Evaluations so far.
    pub fn evaluations(&self) -> usize {
        self.points.lock().unwrap_or_else(|e| e.into_inner()).len()
    }

    /// Whether some point passed a complete screening.
    pub fn has_pass(&self) -> bool {
        self.points
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .iter()
            .any(|p| p.merit.fails == 0 && p.merit.complete)
    }

    /// Every point evaluated, in the order screened.
    pub fn points(&self) -> Vec<Point> {
        self.points.lock().unwrap_or_else(|e| e.into_inner()).clone()
    }
}

/// The lowest-scoring point (the first of equals).
pub fn best_of(points: &[Point], reference: f64) -> Option<&Point> {
    points.iter().reduce(
        |a, b| {
            if b.merit.score(reference) < a.merit.score(reference) { b } else { a }
        },
    )
}

struct Swarm<'a, 'b>(&'a Archive<'b>);

impl CostFunction for Swarm<'_, '_> {
    type Param = Vec<f64>;
    type Output = f64;
    fn cost(&self, x: &Vec<f64>) -> Result<f64, ArgminError> {
        Ok(self.0.scores(std::slice::from_ref(x))[0])
    }
    fn bulk_cost<P>(&self, params: &[P]) -> Result<Vec<f64>, ArgminError>
    where
        P: std::borrow::Borrow<Vec<f64>> + argmin::core::SyncAlias,
    {
        Ok(self.0.scores(params))
    }
}

/// Runs argmin's particle swarm (SPSO 2011 weights) over `space` with `particles` particles
/// for `iterations` iterations, seeded; every evaluation lands in `archive`.
///
/// # Errors
/// argmin's own (none are expected for a valid box).
pub fn swarm(
    space: &Space,
    archive: &Archive<'_>,
    particles: usize,
    iterations: u64,
    seed: u64,
) -> Result<(), ArgminError> {
    let bounds = space.bounds();
    let solver = ParticleSwarm::new(bounds, particles)
        .with_rng_generator(Xoshiro256PlusPlus::seed_from_u64(seed));
    Executor::new(Swarm(archive), solver).configure(|s| s.max_iters(iterations)).run()?;
    Ok(())
}

/// Coordinate pattern search from `start`: each round polls every coordinate one step up and
/// down (a whole number by one, a log coordinate by `step` of its range, a material by every
/// other one), in parallel, and moves to the best poll that lowers the score; with none, the
/// log step halves. Stops when the step is below `min_step` or after `max_rounds` rounds.
pub fn polish(
    space: &Space,
    archive: &Archive<'_>,
    start: &[f64],
    max_rounds: usize,
    min_step: f64,
) -> Vec<f64> {
    let (lo, hi) = space.bounds();
    let mut x = start.to_vec();
    let mut best = archive.scores(std::slice::from_ref(&x))[0];
    let mut step = 0.125;
    for _ in 0..max_rounds {
        if step < min_step {
            break;
        }
        let mut polls: Vec<Vec<f64>> = Vec::new();
        for (i, f) in space.free.iter().enumerate() {
            let deltas: Vec<f64> = match &f.dim {
                Dim::Integer { .. } => vec![-1.0, 1.0],
                Dim::Log { .. } => {
                    let d = step * (hi[i] - lo[i]);
                    vec![-d, d]
                }
                Dim::Choice(names) => {
                    let now = x[i].floor() as usize;
                    (0..names.len()).filter(|&k| k != now).map(|k| k as f64 + 0.5 - x[i]).collect()
                }
            };
            for d in deltas {
                let mut p = x.clone();
                p[i] = (p[i] + d).clamp(lo[i], hi[i]);
                if p[i] != x[i] {
                    polls.push(p);
                }
            }
        }
        let scores = archive.scores(&polls);
        let scored = scores.into_iter().zip(polls);
        match scored.reduce(|a, b| if b.0 < a.0 { b } else { a }) {
            Some((s, p)) if s < best - 1e-12 => {
                best = s;
                x = p;
            }
            _ => step /= 2.0,
        }
    }
    x
}
