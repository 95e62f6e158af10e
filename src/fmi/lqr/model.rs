//! The controller model behind a set's LQR FMU: its table's rows mapped onto a [`Design`],
//! or a [`Schedule`] of designs, and the controller's state: the angle error's integral and
//! the past signals of a feedback delay.

use super::design::{
    Laws, designs, flag, integral_weight, law_of, limits, predictor, setting, strategy,
};
use super::history::{History, Sample};
use super::playback::{Playback, from_plan, plan_text, playback, read_plan};
use crate::codec::{Reader, Writer};
use crate::control::internal_model::InternalModel;
use crate::control::law::{Excitation, Law, Reference};
use crate::control::lqr::{Design, Limits};
use crate::control::predictor::Predictor;
use crate::control::schedule::Schedule;
use crate::fmi::description::{Description, Variable};
use crate::fmi::parameters;
use crate::fmi::rows::{Control, ScheduleEntry, Source, Stored, Table};
use crate::fmi::set::SetSpec;
use crate::fmi::store::Store;
use crate::fmi::{Category, Log, Model, StepFailure};
use crate::params::Params;
use nalgebra::SVector;
use std::marker::PhantomData;
use std::sync::Arc;

/// The controller model of the set `S` with `M` muscles and N = 2 + 3M states.
#[derive(Debug, Clone)]
pub struct LqrModel<S: SetSpec, const M: usize, const N: usize> {
    /// The parameters and the signals.
    pub(super) store: Store,
    /// The values `design` was made from (the store at the last successful design): the
    /// excitations follow them until the next design, whatever was set since.
    pub(super) designed_for: Store,
    pub(super) design: Design<N, M>,
    /// The designs of the grid, with scheduling.
    pub(super) schedule: Option<Schedule<N, M>>,
    /// With model_following, the laws without integral action that drive the internal model.
    model_laws: Option<Laws<N, M>>,
    /// ξ = ∫(θ − θr) dt, with integral action.
    integral: f64,
    /// The time of the present communication point.
    time: f64,
    history: History<N, M>,
    /// With a delay and `predictor`, the linear model that predicts over it.
    predictor: Option<Predictor<N, M>>,
    /// The plant parameters of the design.
    params: Params<M>,
    /// With `model_following`, the internal model (from the first step on).
    internal: Option<InternalModel<N>>,
    /// Whether the reference is outside the schedule (warned once per excursion).
    outside: bool,
    /// The planned movement of `movement.file` and its gains (fixed after initialisation:
    /// shared by the saved states).
    playback: Option<Arc<Playback<N, M>>>,
    set: PhantomData<S>,
}

impl<S: SetSpec, const M: usize, const N: usize> LqrModel<S, M, N> {
    fn table() -> &'static Table {
        &S::tables().expect("instantiation checked the set").lqr
    }

    fn designed(values: &Store) -> Self {
        let ((design, schedule), model_laws, params) =
            designs::<S, M, N>(values).expect("the default design exists");
        Self {
            model_laws,
            store: values.clone(),
            designed_for: values.clone(),
            predictor: predictor(values, &design),
            params,
            internal: None,
            design,
            schedule,
            integral: 0.0,
            time: 0.0,
            history: History::default(),
            outside: false,
            playback: None,
            set: PhantomData,
        }
    }

    fn signals(&self) -> [f64; N] {
        std::array::from_fn(|k| self.store.value(Stored::Signal(k)))
    }

    /// The signals the law acts on: the present ones, or those of `feedback_delay` ago.
    fn delayed_signals(&self) -> [f64; N] {
        let delay = setting(&self.designed_for, Control::FeedbackDelay);
        let now = self.signals();
        if delay == 0.0 {
            return now;
        }
        self.history.signals_at(self.time - delay, self.time, &now)
    }

    /// The state the law acts on: C⁻¹ of the delayed signals, or with the predictor the
    /// linear model's state now from them and the excitations sent since.
    fn estimate(&self, delayed: &[f64; N]) -> [f64; N] {
        let x = self.design.reconstruct(delayed);
        let Some(predictor) = &self.predictor else {
            return x;
        };
        let since = self.time - setting(&self.designed_for, Control::FeedbackDelay);
        let now = self.time;
        let mut samples = self.history.samples().peekable();
        let segments = std::iter::from_fn(move || {
            let s = samples.next()?;
            let end = samples.peek().map_or(now, |next| next.time);
            Some((end.min(now) - s.time.max(since), s.excitation))
        });
        // About the equilibrium held now: the schedule's at the reference (its own holding
        // excitations, whatever the feedforward), or the design's.
        let point = match (&self.schedule, self.reference()) {
            (Some(schedule), Some(r)) => {
                let law = schedule.at(r.angle);
                (law.x_op, law.u_op)
            }
            _ => (self.design.linearization.x, self.design.linearization.u),
        };
        predictor.predict(&x, (&point.0, &point.1), segments)
    }

    /// The reference the law follows, clamped into the schedule; None to hold the design.
    fn reference(&self) -> Option<Reference> {
        let values = &self.designed_for;
        let follows = flag(values, Control::Tracking) || self.schedule.is_some();
        follows.then(|| {
            let angle = self.store.value(Stored::Control(Control::ReferenceAngle));
            let velocity = self
                .store
                .value(Stored::Control(Control::ReferenceVelocity));
            let angle = match &self.schedule {
                Some(s) => angle.clamp(s.range().0, s.range().1),
                None => angle,
            };
            Reference { angle, velocity }
        })
    }

    /// The law at the reference.
    fn law(&self, reference: Option<Reference>) -> Law<N, M> {
        let feedforward = flag(&self.designed_for, Control::Feedforward);
        law_of(
            (&self.design, self.schedule.as_ref()),
            reference,
            feedforward,
        )
    }

    /// With model_following, the law of the internal model's loop at the reference.
    fn model_law(&self, reference: Option<Reference>) -> Option<Law<N, M>> {
        let feedforward = flag(&self.designed_for, Control::Feedforward);
        let (design, schedule) = self.model_laws.as_ref()?;
        Some(law_of((design, schedule.as_ref()), reference, feedforward))
    }

    /// The excitations now, the measured angle (of the delayed signals, not predicted: a
    /// model's prediction is biased for an arm unlike it, and the integral would null the
    /// bias rather than the error) and the law.
    fn command(&self) -> (Excitation<M>, f64, Law<N, M>) {
        let y = self.delayed_signals();
        let x = self.estimate(&y);
        let measured = match self.predictor {
            Some(_) => self.design.reconstruct(&y)[0],
            None => x[0],
        };
        let reference = self.reference();
        let law = match &self.playback {
            Some(playback) => playback.law(
                self.time,
                setting(&self.designed_for, Control::FeedbackDelay),
            ),
            None => self.law(reference),
        };
        let limits = limits(&self.designed_for);
        let mut command = match self.model_law(reference) {
            // Before the first step the model is where the arm is.
            Some(model_law) => {
                let xm = self.internal.map_or(x, |m| m.x);
                let um = model_law.excitation(&xm, reference, 0.0, limits).applied;
                law.about(&x, (&xm, &um), self.integral, limits)
            }
            None => law.excitation(&x, reference, self.integral, limits),
        };
        if !command.applied.iter().all(|u| u.is_finite()) {
            command.applied = self.saturated(&law, &y, reference, limits);
        }
        (command, measured, law)
    }

    /// The law for signals so large that K (x̂ − x*) overflows: evaluated on the deviation
    /// scaled to at most 1 and scaled back, which gives ±∞ at worst, never NaN.
    fn saturated(
        &self,
        law: &Law<N, M>,
        y: &[f64; N],
        reference: Option<Reference>,
        limits: Limits,
    ) -> [f64; M] {
        let target = law.target(reference);
        // Halves, so that the deviation itself cannot overflow.
        let half_x = self.design.reconstruct(&y.map(|v| v / 2.0));
        let half: [f64; N] = std::array::from_fn(|k| half_x[k] - target[k] / 2.0);
        let scale = half.iter().fold(0.0_f64, |m, e| m.max(e.abs()));
        let direction = law.gain * SVector::from(half.map(|e| e / scale));
        std::array::from_fn(|i| {
            (law.u_op[i] - direction[i] * (2.0 * scale) - law.integral_gain[i] * self.integral)
                .clamp(limits.min, limits.max)
        })
    }

    /// u = un − K (x̂ − x*) − Kξ ξ within [u_min, u_max] of the design.
    pub(super) fn excitation(&self) -> [f64; M] {
        self.command().0.applied
    }

    /// The law at grid point j (0-based) of the schedule, or the design's.
    fn grid_point(&self, j: usize) -> (f64, Law<N, M>) {
        match &self.schedule {
            Some(s) => {
                let j = j.min(s.angles.len() - 1);
                (s.angles[j], s.laws[j].clone())
            }
            None => (
                self.designed_for.value(Stored::OperatingAngle),
                Law::of(&self.design),
            ),
        }
    }

    /// The value of a computed variable, by its source; None for a source no controller
    /// computes.
    pub(super) fn read(&self, source: Source) -> Option<f64> {
        let lin = &self.design.linearization;
        Some(match source {
            Source::Excitation(i) => self.excitation()[i],
            Source::Gain(i, k) => self.design.gain[(i, k)],
            Source::OperatingState(k) => lin.x[k],
            Source::OperatingExcitation(i) => lin.u[i],
            Source::IntegralGain(i) => self.design.integral_gain[i],
            Source::Integral => self.integral,
            Source::Schedule(j, entry) => {
                let (angle, law) = self.grid_point(j);
                match entry {
                    ScheduleEntry::Angle => angle,
                    ScheduleEntry::State(k) => law.x_op[k],
                    ScheduleEntry::Excitation(i) => law.u_op[i],
                    ScheduleEntry::Gain(i, k) => law.gain[(i, k)],
                    ScheduleEntry::IntegralGain(i) => law.integral_gain[i],
                }
            }
            Source::Stored(stored) => self.store.value(stored),
            Source::Time
            | Source::Physical(_)
            | Source::Signal(_)
            | Source::Derivative(_)
            | Source::Guard(_)
            | Source::Holding(_) => return None,
        })
    }

    /// With `model_following`, the internal model's angle now, the model then advanced to
    /// `t_end` under its own law (started at the law's estimate at the first step); None
    /// without.
    fn internal_angle(&mut self, limits: Limits, t_end: f64) -> Result<Option<f64>, String> {
        let reference = self.reference();
        let Some(law) = self.model_law(reference) else {
            return Ok(None);
        };
        let estimate = self.estimate(&self.delayed_signals());
        let (params, time) = (&self.params, self.time);
        let model = self
            .internal
            .get_or_insert_with(|| InternalModel::start(params, time, estimate));
        let angle = model.x[0];
        model
            .advance(params, &law, reference, limits, (time, t_end))
            .map_err(|e| format!("the internal model failed at t = {time} s: {e}"))?;
        Ok(Some(angle))
    }

    /// Warns once when the reference leaves the schedule's range, and logs its return.
    fn watch_reference(&mut self, log: &dyn Log) {
        let Some(schedule) = &self.schedule else {
            return;
        };
        let angle = self.store.value(Stored::Control(Control::ReferenceAngle));
        let (low, high) = schedule.range();
        let outside = !(low..=high).contains(&angle);
        if outside && !self.outside {
            log.log(
                Category::Warning,
                &format!(
                    "reference.angle = {angle} rad is outside the schedule [{low}, {high}] \
                     rad at t = {} s: the law of {} rad is used until it returns",
                    self.time,
                    angle.clamp(low, high)
                ),
            );
        } else if !outside && self.outside {
            log.log(
                Category::Events,
                &format!(
                    "reference.angle = {angle} rad is back inside the schedule at t = {} s",
                    self.time
                ),
            );
        }
        self.outside = outside;
    }
}

impl<S: SetSpec, const M: usize, const N: usize> Model for LqrModel<S, M, N> {
    fn description() -> &'static Description {
        S::tables().map_or(&crate::fmi::description::UNUSABLE, |t| t.lqr.description)
    }

    fn availability() -> Result<(), String> {
        parameters::availability::<S, M>()
    }

    fn new() -> Self {
        // The start values' design is the same for every instance and every fmi3Reset (a
        // parameter study resets between runs): made once per process and set.
        let store = Store::new(Self::table());
        let cached = S::tables()
            .expect("instantiation checked the set")
            .default_design
            .get_or_init(|| Box::new(Self::designed(&store)));
        cached
            .downcast_ref::<Self>()
            .expect("the set's size is the model's")
            .clone()
    }

    fn variable(&self, vr: u32) -> Option<&'static Variable> {
        self.store.table().variable(vr)
    }

    fn float64(&self, vr: u32) -> f64 {
        let table = self.store.table();
        let k = table.checked_position(vr);
        let row = &table.rows[k];
        match row.source {
            Source::Stored(_) => self.store.at(k),
            source => self.read(source).unwrap_or_else(|| {
                panic!(
                    "{}: the controller computes no {source:?}",
                    row.variable.name
                )
            }),
        }
    }

    /// The excitations asked for together come from one evaluation of the law.
    fn float64s(&self, vrs: &[u32], values: &mut [f64]) {
        let table = self.store.table();
        let mut excitation = None;
        for (&vr, value) in vrs.iter().zip(values) {
            *value = match table.rows[table.checked_position(vr)].source {
                Source::Excitation(i) => excitation.get_or_insert_with(|| self.excitation())[i],
                _ => self.float64(vr),
            };
        }
    }

    fn set_float64(&mut self, vr: u32, value: f64) {
        let k = self.store.table().checked_position(vr);
        self.store.set_at(k, value);
    }

    fn int64(&self, vr: u32) -> i64 {
        let k = self.store.table().checked_position(vr);
        self.store.at(k) as i64
    }

    fn set_int64(&mut self, vr: u32, value: i64) {
        self.set_float64(vr, value as f64);
    }

    fn string(&self, vr: u32) -> &str {
        self.store.text_at(self.store.table().checked_position(vr))
    }

    fn set_string(&mut self, vr: u32, text: &str) {
        let k = self.store.table().checked_position(vr);
        self.store.set_text_at(k, text);
    }

    fn initialize(&mut self, start_time: f64, log: &dyn Log) -> Result<(), String> {
        ((self.design, self.schedule), self.model_laws, self.params) =
            designs::<S, M, N>(&self.store)?;
        self.playback = playback::<S, M, N>(&self.store, &self.params)?.map(Arc::new);
        self.designed_for = self.store.clone();
        self.internal = None;
        self.predictor = predictor(&self.store, &self.design);
        self.integral = 0.0;
        self.time = start_time;
        self.history = History::default();
        self.outside = false;
        let scheduled = self.schedule.as_ref().map_or(String::new(), |s| {
            let (low, high) = s.range();
            format!(
                ", scheduled on {} angles over [{low}, {high}] rad",
                s.angles.len()
            )
        });
        log.log(
            Category::Events,
            &format!(
                "designed the {} LQR{} at θn = {} rad, r = {}: closed-loop spectral abscissa {}{scheduled}",
                strategy(&self.store).name(),
                if integral_weight(&self.store).is_some() { "I" } else { "" },
                self.store.value(Stored::OperatingAngle),
                self.store.value(Stored::InputScale),
                self.design.closed_loop_abscissa
            ),
        );
        if let Some(playback) = &self.playback {
            log.log(
                Category::Events,
                &format!(
                    "movement.file = {:?}: {}",
                    self.store.text(Stored::Control(Control::MovementFile)),
                    playback.summary()
                ),
            );
        }
        self.watch_reference(log);
        Ok(())
    }

    fn step(&mut self, t_end: f64, log: &dyn Log) -> Result<(), StepFailure> {
        let values = &self.designed_for;
        let delay = setting(values, Control::FeedbackDelay);
        let integral = integral_weight(values).is_some();
        if integral || delay > 0.0 {
            let (command, angle, law) = self.command();
            if integral {
                let limits = limits(values);
                let error = match self.internal_angle(limits, t_end) {
                    Ok(Some(model_angle)) => angle - model_angle,
                    Ok(None) => angle - law.target(self.reference())[0],
                    Err(e) => return Err(StepFailure(e)),
                };
                // No bound on ξ beyond that: at a loaded arm's equilibrium the state
                // feedback pulls against it, and ξ must outgrow any range the excitations
                // alone would suggest (the Monte Carlo of docs/sweeps.md found 18 arms held
                // off by such a bound).
                if law.integrates(&command, error, limits) {
                    self.integral += (t_end - self.time) * error;
                }
            }
            if delay > 0.0 {
                if let Some(predictor) = &mut self.predictor {
                    predictor.prepare(t_end - self.time);
                }
                let sample = Sample {
                    time: self.time,
                    signals: self.signals(),
                    excitation: command.applied,
                };
                self.history.record(sample, delay);
            }
        }
        self.watch_reference(log);
        self.time = t_end;
        Ok(())
    }

    fn encode(&self, out: &mut Vec<u8>) {
        let mut w = Writer(out);
        self.store.encode(&mut w);
        self.designed_for.encode(&mut w);
        w.f64(self.integral).f64(self.time).u8(self.outside as u8);
        self.history.encode(&mut w);
        match &self.internal {
            None => w.u8(0),
            Some(model) => w.u8(1).f64s(&model.x).u32(model.mode),
        };
        // The plan itself, not its file, which may have changed since.
        match &self.playback {
            None => w.u8(0),
            Some(playback) => w.u8(1).bytes(&plan_text::<S, M>(&playback.plan)),
        };
    }

    fn decode(bytes: &[u8], _initialized: bool) -> Result<Self, String> {
        let mut r = Reader::new(bytes);
        let empty = Store::new(Self::table());
        let malformed = |e: String| format!("malformed controller state: {e}");
        let store = empty.decode(&mut r).map_err(malformed)?;
        let designed_for = empty.decode(&mut r).map_err(malformed)?;
        let field = |e: crate::codec::Malformed| malformed(e.0.to_string());
        let integral = r.f64().map_err(field)?;
        let time = r.f64().map_err(field)?;
        let outside = r.u8().map_err(field)? != 0;
        let history = History::decode(&mut r).map_err(field)?;
        let internal = match r.u8().map_err(field)? {
            0 => None,
            _ => Some(InternalModel {
                x: r.f64s().map_err(field)?,
                mode: r.u32().map_err(field)?,
            }),
        };
        let plan = match r.u8().map_err(field)? {
            0 => None,
            _ => {
                let text = std::str::from_utf8(r.bytes().map_err(field)?)
                    .map_err(|_| malformed("the plan is not UTF-8".into()))?;
                Some(read_plan::<S, M>(text).map_err(malformed)?)
            }
        };
        r.finish().map_err(field)?;
        if !(integral.is_finite() && time.is_finite()) {
            return Err(malformed(format!(
                "ξ = {integral} rad·s and t = {time} s must be finite"
            )));
        }
        history.check(time).map_err(malformed)?;
        if let Some(model) = &internal
            && !(model.x.iter().all(|v| v.is_finite()) && model.mode < 1 << M)
        {
            return Err(malformed(format!(
                "the internal model's state {:?} in mode {} is not one",
                model.x, model.mode
            )));
        }
        // The design is a function of its parameters: recompute it.
        let ((design, schedule), model_laws, params) = designs::<S, M, N>(&designed_for)
            .map_err(|e| format!("the saved design parameters admit no design: {e}"))?;
        let playback = plan
            .map(|plan| from_plan(&designed_for, &params, plan).map(Arc::new))
            .transpose()
            .map_err(|e| format!("the saved plan admits no playback: {e}"))?;
        Ok(Self {
            model_laws,
            predictor: predictor(&designed_for, &design),
            params,
            internal,
            store,
            designed_for,
            design,
            schedule,
            integral,
            time,
            history,
            outside,
            playback,
            set: PhantomData,
        })
    }
}
