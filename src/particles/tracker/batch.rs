//! The tracker's integrator: the variable-step [`AdamsBatch`] for adaptive
//! settings, the block-wise [`AdamsFixedBatch`] (constant weights, one time
//! grid) for fixed steps.

use crate::ode::{
    AbmParams, AbmStats, AdamsBatch, AdamsFixedBatch, BatchOutcome, BatchSystem, EachSystem, OdeError, StepControl,
};

/// Either batch integrator, behind the one interface the tracker uses.
pub(super) enum Batch {
    Variable(AdamsBatch),
    Fixed(AdamsFixedBatch),
}

impl Batch {
    /// `m` particles of `n` values each, all starting at time 0.
    pub fn new(n: usize, params: AbmParams, m: usize, y0: Vec<f64>) -> Result<Self, OdeError> {
        Ok(match params.control {
            StepControl::Fixed { .. } => Batch::Fixed(AdamsFixedBatch::new(n, params, 0.0, y0)?),
            StepControl::Adaptive { .. } => Batch::Variable(AdamsBatch::new(n, params, vec![0.0; m], y0)?),
        })
    }

    pub fn integrate<B: BatchSystem>(&mut self, sys: &B, t_end: f64) -> Result<AbmStats, OdeError> {
        match self {
            Batch::Variable(b) => b.integrate(sys, t_end),
            Batch::Fixed(b) => b.integrate(&EachSystem::new(sys)?, t_end),
        }
    }

    pub fn t(&self) -> &[f64] {
        match self {
            Batch::Variable(b) => &b.t,
            Batch::Fixed(b) => b.t(),
        }
    }

    pub fn y(&self) -> &[f64] {
        match self {
            Batch::Variable(b) => &b.y,
            Batch::Fixed(b) => b.y(),
        }
    }

    pub fn outcome(&self) -> &[BatchOutcome] {
        match self {
            Batch::Variable(b) => &b.outcome,
            Batch::Fixed(b) => b.outcome(),
        }
    }
}
