//! Saved FMU states (fmi3GetFMUState and SetFMUState, fmi2GetFMUstate and SetFMUstate) and
//! their serialized form: a header, the model's payload and a CRC-32, with the checks that
//! a truncated, corrupted, foreign or impossible blob fails.

use super::logging::Sink;
use super::{Instance, Interface, State, Status, allowed};
use crate::codec::{Reader, Writer};
use crate::fmi::Model;

/// A saved FMU state: the model and the instance's own variables.
#[derive(Debug, Clone)]
pub struct SavedState<M> {
    model: M,
    state: State,
    time: f64,
    start_time: f64,
    stop_time: Option<f64>,
    initialized: bool,
}

/// Header of a serialized FMU state.
const MAGIC: &[u8; 8] = b"FOREARM\0";
/// Version of the serialized format; a blob of another version is rejected. Version 2: the
/// controller's state holds the parameters of its design too. Version 3: the plant's
/// integrator holds its landing method and the last landing's error estimate. Both FMI
/// versions write and read it (the FMI 2 states stepFailed and error have codes of their own).
const FORMAT_VERSION: u8 = 3;

impl<M: Model, S: Sink> Instance<M, S> {
    /// A copy of the current state for fmi3GetFMUState, fmi2GetFMUstate.
    pub fn save(&mut self) -> Result<SavedState<M>, Status> {
        self.check(self.names().get_fmu_state, allowed::SETTABLE)?;
        Ok(SavedState {
            model: self.model.clone(),
            state: self.state,
            time: self.time,
            start_time: self.start_time,
            stop_time: self.stop_time,
            initialized: self.initialized,
        })
    }

    /// fmi3SetFMUState, fmi2SetFMUstate. A state of the other interface's state machine
    /// (Step Mode; Event or Continuous-Time Mode) is refused.
    pub fn restore(&mut self, saved: &SavedState<M>) -> Status {
        let f = self.names().set_fmu_state;
        if let Err(status) = self.check(f, allowed::SETTABLE) {
            return status;
        }
        let model_exchange = matches!(saved.state, State::EventMode | State::ContinuousTimeMode);
        let co_simulation = matches!(saved.state, State::StepMode | State::StepFailed);
        let foreign = match self.interface {
            Interface::CoSimulation => model_exchange,
            Interface::ModelExchange => co_simulation,
        };
        if foreign {
            return self.error(format!(
                "{f}: the state was saved in {} by an instance of the other interface \
                 (co-simulation or Model Exchange)",
                saved.state.name(S::VERSION)
            ));
        }
        self.model = saved.model.clone();
        self.state = saved.state;
        self.time = saved.time;
        self.start_time = saved.start_time;
        self.stop_time = saved.stop_time;
        self.initialized = saved.initialized;
        Status::Ok
    }

    /// The serialized form of a saved state: header, payload, CRC-32.
    pub fn serialize(&mut self, saved: &SavedState<M>) -> Result<Vec<u8>, Status> {
        self.check(self.names().serialize_fmu_state, allowed::SETTABLE)?;
        let mut payload = Vec::new();
        saved.model.encode(&mut payload);
        let mut out = Vec::with_capacity(payload.len() + 128);
        out.extend_from_slice(MAGIC);
        let mut w = Writer(&mut out);
        w.u8(FORMAT_VERSION)
            .bytes(M::description().instantiation_token.as_bytes())
            .u8(saved.state.code())
            .u8(u8::from(saved.initialized))
            .f64(saved.time)
            .f64(saved.start_time)
            .f64(saved.stop_time.unwrap_or(f64::NAN))
            .bytes(&payload);
        let checksum = crc32fast::hash(&out);
        Writer(&mut out).u32(checksum);
        Ok(out)
    }

    /// Reads a serialized state, of either FMI version; a truncated, corrupted or foreign
    /// blob is an error.
    pub fn deserialize(&mut self, bytes: &[u8]) -> Result<SavedState<M>, Status> {
        let f = self.names().deserialize_fmu_state;
        self.check(f, allowed::SETTABLE)?;
        match Self::parse(bytes) {
            Ok(saved) => Ok(SavedState {
                state: S::VERSION.admit(saved.state),
                ..saved
            }),
            Err(reason) => {
                Err(self.error(format!("{f}: rejected {} bytes: {reason}", bytes.len())))
            }
        }
    }

    fn parse(bytes: &[u8]) -> Result<SavedState<M>, String> {
        if bytes.len() < MAGIC.len() + 4 || &bytes[..MAGIC.len()] != MAGIC {
            return Err("not a state of this project's FMUs (no header)".into());
        }
        let (body, tail) = bytes.split_at(bytes.len() - 4);
        let stored = u32::from_le_bytes(tail.try_into().expect("4 bytes"));
        if crc32fast::hash(body) != stored {
            return Err("the checksum does not match: the data is corrupted".into());
        }
        let malformed = |e: crate::codec::Malformed| e.0.to_string();
        let mut r = Reader::new(&body[MAGIC.len()..]);
        let version = r.u8().map_err(malformed)?;
        if version != FORMAT_VERSION {
            return Err(format!(
                "format version {version}, this FMU reads version {FORMAT_VERSION}"
            ));
        }
        let token = r.bytes().map_err(malformed)?;
        let expected = M::description().instantiation_token;
        if token != expected.as_bytes() {
            return Err(format!(
                "it belongs to another FMU (instantiation token {:?}, expected {expected:?})",
                String::from_utf8_lossy(token)
            ));
        }
        let state = State::from_code(r.u8().map_err(malformed)?).ok_or("unknown FMI state")?;
        let initialized = match r.u8().map_err(malformed)? {
            0 => false,
            1 => true,
            _ => return Err("malformed flag".into()),
        };
        let time = r.f64().map_err(malformed)?;
        let start_time = r.f64().map_err(malformed)?;
        let stop = r.f64().map_err(malformed)?;
        // An intact checksum does not make the times possible (a foreign or crafted writer).
        if !(time.is_finite() && start_time.is_finite()) || time < start_time {
            return Err(format!(
                "time = {time} s, startTime = {start_time} s: both must be finite, time not \
                 before startTime"
            ));
        }
        // NaN stands for no stop time; +∞ is a stop time fmi3EnterInitializationMode accepts.
        if stop < start_time {
            return Err(format!(
                "stopTime = {stop} s is before startTime = {start_time} s"
            ));
        }
        let model = M::decode(r.bytes().map_err(malformed)?, initialized)?;
        r.finish().map_err(malformed)?;
        Ok(SavedState {
            model,
            state,
            time,
            start_time,
            stop_time: (!stop.is_nan()).then_some(stop),
            initialized,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::super::test_support::{Recorder, instance2, last, reach2, stepping};
    use super::*;
    use crate::fmi::lqr::{self, LqrModel};
    use crate::fmi::plant::{self, PlantModel};

    #[test]
    fn a_blob_with_a_valid_checksum_but_a_refused_value_is_rejected() {
        // Found by fuzz/deserialize: a blob's CRC only shows it is intact, not that its
        // writer checked the values; u_min = NaN restored made fmi3GetFloat64(u1) panic.
        let recorder = Recorder::default();
        let messages = recorder.0.clone();
        let mut i: Instance<LqrModel, Recorder> = Instance::new(
            "test",
            lqr::DESCRIPTION.instantiation_token,
            false,
            recorder,
        )
        .map_err(|(_, message)| message)
        .unwrap();
        for (value, reason) in [
            (f64::NAN, "u_min = NaN is not finite"),
            (2.0, "u_min = 2 is outside its range [0, 1]"),
        ] {
            let mut saved = i.save().unwrap();
            saved.model.set_float64(lqr::U_MIN, value);
            let bytes = i.serialize(&saved).unwrap();
            assert!(i.deserialize(&bytes).is_err(), "u_min = {value} restored");
            assert!(last(&messages).contains(reason), "{}", last(&messages));
        }
    }

    #[test]
    fn a_blob_with_a_valid_checksum_but_impossible_times_is_rejected() {
        // With a NaN time fmi3DoStep would accept any communication point.
        let (mut i, messages) = stepping();
        let good = i.save().unwrap();
        let with = |edit: &dyn Fn(&mut SavedState<PlantModel>)| {
            let mut saved = good.clone();
            edit(&mut saved);
            saved
        };
        for (saved, reason) in [
            (with(&|s| s.time = f64::NAN), "time = NaN s"),
            (with(&|s| s.time = f64::INFINITY), "time = inf s"),
            (
                with(&|s| s.time = s.start_time - 1.0),
                "time not before startTime",
            ),
            (
                with(&|s| s.stop_time = Some(s.start_time - 1.0)),
                "is before startTime",
            ),
        ] {
            let bytes = i.serialize(&saved).unwrap();
            assert!(i.deserialize(&bytes).is_err(), "{reason}: accepted");
            assert!(last(&messages).contains(reason), "{}", last(&messages));
        }
        let endless = with(&|s| s.stop_time = Some(f64::INFINITY));
        let bytes = i.serialize(&endless).unwrap();
        assert!(
            i.deserialize(&bytes).is_ok(),
            "an infinite stop time is a stop time"
        );
    }

    #[test]
    fn serialized_states_round_trip_and_bad_blobs_are_rejected() {
        let (mut i, _) = stepping();
        i.set_float64(&[plant::U1], &[0.3]);
        for k in 0..50 {
            i.do_step(k as f64 * 1e-3, 1e-3);
        }
        let saved = i.save().unwrap();
        let bytes = i.serialize(&saved).unwrap();
        for k in 50..80 {
            i.do_step(k as f64 * 1e-3, 1e-3);
        }
        let mut end = [0.0];
        i.get_float64(&[plant::ANGLE], &mut end);
        let restored = i.deserialize(&bytes).unwrap();
        assert_eq!(i.restore(&restored), Status::Ok);
        for k in 50..80 {
            i.do_step(k as f64 * 1e-3, 1e-3);
        }
        let mut again = [0.0];
        i.get_float64(&[plant::ANGLE], &mut again);
        assert_eq!(end, again);
        let mut flipped = bytes.clone();
        flipped[bytes.len() / 2] ^= 0x10;
        for (blob, reason) in [
            (&bytes[..bytes.len() - 1], "checksum"),
            (&flipped[..], "checksum"),
            (&b"not a state at all"[..], "no header"),
            (&[][..], "no header"),
        ] {
            let (mut fresh, messages) = stepping();
            assert!(fresh.deserialize(blob).is_err());
            assert_eq!(fresh.state(), State::Terminated);
            assert!(last(&messages).contains(reason), "{}", last(&messages));
        }
        let mut foreign = bytes.clone();
        let token = plant::DESCRIPTION.instantiation_token.as_bytes();
        let at = foreign
            .windows(token.len())
            .position(|w| w == token)
            .unwrap();
        foreign[at + 1] = b'0';
        let body = foreign.len() - 4;
        let checksum = crc32fast::hash(&foreign[..body]).to_le_bytes();
        foreign[body..].copy_from_slice(&checksum);
        let (mut fresh, messages) = stepping();
        assert!(fresh.deserialize(&foreign).is_err());
        assert!(
            last(&messages).contains("belongs to another FMU"),
            "{}",
            last(&messages)
        );
    }

    /// One core, one state format: a state serialized through either interface restores
    /// through the other and continues bit for bit; FMI 2's own states become the FMI 3
    /// states they correspond to.
    #[test]
    fn serialized_states_cross_between_fmi_versions() {
        let run = |i: &mut dyn FnMut(f64) -> [f64; 2]| {
            (0..30)
                .map(|k| i(1e-3 * (k + 5) as f64))
                .collect::<Vec<_>>()
        };
        let (mut fmi2, _) = reach2(State::StepMode);
        fmi2.set_float64(&[plant::U1], &[0.4]);
        for k in 1..5 {
            fmi2.do_step(1e-3 * k as f64, 1e-3);
        }
        let saved = fmi2.save().unwrap();
        let bytes = fmi2.serialize(&saved).unwrap();
        let mut step2 = |t: f64| {
            fmi2.do_step(t, 1e-3);
            let mut v = [0.0; 2];
            fmi2.get_float64(&[plant::ANGLE, plant::TENDON_FORCE], &mut v);
            v
        };
        let expected = run(&mut step2);
        let (mut fmi3, _) = stepping();
        let saved = fmi3.deserialize(&bytes).unwrap();
        assert_eq!(fmi3.restore(&saved), Status::Ok);
        let mut step3 = |t: f64| {
            fmi3.do_step(t, 1e-3);
            let mut v = [0.0; 2];
            fmi3.get_float64(&[plant::ANGLE, plant::TENDON_FORCE], &mut v);
            v
        };
        assert_eq!(run(&mut step3), expected);

        for (state, as_fmi3) in [
            (State::StepFailed, State::StepMode),
            (State::Error, State::Terminated),
        ] {
            let (mut source, _) = reach2(state);
            let saved = source.save().unwrap();
            let bytes = source.serialize(&saved).unwrap();
            let (mut fmi3, _) = stepping();
            let saved = fmi3.deserialize(&bytes).unwrap();
            assert_eq!(fmi3.restore(&saved), Status::Ok);
            assert_eq!(fmi3.state(), as_fmi3, "{state:?}");
            let (mut fmi2, _) = instance2();
            let saved = fmi2.deserialize(&bytes).unwrap();
            assert_eq!(fmi2.restore(&saved), Status::Ok);
            assert_eq!(fmi2.state(), state);
        }
    }
}
