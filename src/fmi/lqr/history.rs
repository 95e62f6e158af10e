//! The controller's memory of its past communication points: the signals it was given and
//! the excitations it sent, for the feedback delay and the predictor.

use crate::codec::{Malformed, Reader, Writer};
use std::collections::VecDeque;

/// One communication point: its time, the signals y and the excitations sent.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample<const N: usize, const M: usize> {
    pub time: f64,
    pub signals: [f64; N],
    pub excitation: [f64; M],
}

/// The samples of the last `feedback_delay` and one before, oldest first.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct History<const N: usize, const M: usize> {
    samples: VecDeque<Sample<N, M>>,
}

/// Two times closer than this (relative to 1 s or the time) are one communication point: a
/// delay of k steps finds the sample of k steps ago although t − d rounds differently.
fn same_time(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * a.abs().max(1.0)
}

impl<const N: usize, const M: usize> History<N, M> {
    pub fn samples(&self) -> impl Iterator<Item = &Sample<N, M>> {
        self.samples.iter()
    }

    /// Records a sample and forgets those no longer needed for a delay `delay` at its time.
    pub fn record(&mut self, sample: Sample<N, M>, delay: f64) {
        self.samples.push_back(sample);
        let horizon = sample.time - delay;
        while self.samples.len() > 1 && self.samples[1].time <= horizon {
            self.samples.pop_front();
        }
    }

    /// The signals at `time`, `now` being the present ones at `present`: a sample's own at its
    /// time, linearly interpolated between two, the first before the first.
    pub fn signals_at(&self, time: f64, present: f64, now: &[f64; N]) -> [f64; N] {
        let point = |k: usize| -> (f64, &[f64; N]) {
            self.samples
                .get(k)
                .map_or((present, now), |s| (s.time, &s.signals))
        };
        let (first, y0) = point(0);
        if time <= first || same_time(time, first) {
            return *y0;
        }
        for k in 0..self.samples.len() {
            let ((t0, y0), (t1, y1)) = (point(k), point(k + 1));
            if same_time(time, t1) {
                return *y1;
            }
            if time < t1 {
                let f = (time - t0) / (t1 - t0);
                return std::array::from_fn(|i| (1.0 - f) * y0[i] + f * y1[i]);
            }
        }
        *now
    }

    /// Why the samples cannot be a history up to `time`: a value not finite, or times that
    /// do not ascend to at most `time`.
    pub fn check(&self, time: f64) -> Result<(), String> {
        let mut last = f64::NEG_INFINITY;
        for s in &self.samples {
            let finite = s.signals.iter().chain(&s.excitation).all(|v| v.is_finite());
            if !(finite && s.time.is_finite()) {
                return Err(format!("a past sample at t = {} s is not finite", s.time));
            }
            if s.time < last || s.time > time {
                return Err(format!(
                    "past samples at t = {last} s and {} s are out of order (now {time} s)",
                    s.time
                ));
            }
            last = s.time;
        }
        Ok(())
    }

    pub fn encode(&self, w: &mut Writer) {
        w.u32(u32::try_from(self.samples.len()).expect("a short history"));
        for s in &self.samples {
            w.f64(s.time).f64s(&s.signals).f64s(&s.excitation);
        }
    }

    pub fn decode(r: &mut Reader) -> Result<Self, Malformed> {
        let count = r.u32()?;
        let mut samples = VecDeque::new();
        for _ in 0..count {
            samples.push_back(Sample {
                time: r.f64()?,
                signals: r.f64s()?,
                excitation: r.f64s()?,
            });
        }
        Ok(Self { samples })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample(time: f64, y: f64) -> Sample<1, 1> {
        Sample {
            time,
            signals: [y],
            excitation: [0.0],
        }
    }

    #[test]
    fn a_delay_of_whole_steps_finds_the_sample_and_between_them_interpolates() {
        let mut h = History::default();
        for k in 0..10 {
            h.record(sample(0.001 * k as f64, k as f64), 0.004);
        }
        let now = 0.01;
        // 0.01 − 0.004 is not exactly 0.006: the sample of 6 ms is found anyway.
        assert_eq!(h.signals_at(now - 0.004, now, &[10.0]), [6.0]);
        assert_eq!(h.signals_at(now - 0.0045, now, &[10.0]), [5.5]);
        // Between the last sample and the present.
        assert_eq!(h.signals_at(now - 0.0005, now, &[10.0]), [9.5]);
        // What is older than 5 ms was forgotten but one: the first kept is at 5 ms.
        assert_eq!(h.samples().next().unwrap().time, 0.005);
        assert_eq!(h.signals_at(-1.0, now, &[10.0]), [5.0]);
    }

    #[test]
    fn without_samples_the_present_is_all_there_is() {
        let h = History::<1, 1>::default();
        assert_eq!(h.signals_at(-0.1, 0.0, &[3.0]), [3.0]);
    }

    #[test]
    fn the_encoding_round_trips() {
        let mut h = History::default();
        h.record(sample(0.0, 1.0), 0.1);
        h.record(sample(0.1, 2.0), 0.1);
        let mut bytes = vec![];
        h.encode(&mut Writer(&mut bytes));
        let mut r = Reader::new(&bytes);
        assert_eq!(History::decode(&mut r).unwrap(), h);
        r.finish().unwrap();
    }
}
