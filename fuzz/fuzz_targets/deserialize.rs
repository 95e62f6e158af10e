//! fmi3DeserializeFMUState of either FMU on arbitrary bytes, and on genuine blobs edited with
//! their checksum recomputed (so that the decoders behind the CRC are reached). A refused blob
//! must give fmi3Error with a message; an accepted one must restore, step, read, serialize
//! and deserialize again. Either way the instance must then restore a good state and step.

#![no_main]

use arbitrary::Arbitrary;
use forearm::fmi::Model;
use forearm::fmi::instance::Status;
use forearm::fmi::lqr::{self, LqrModel};
use forearm::fmi::plant::{self, PlantModel};
use forearm_fuzz::{
    Fixture, Fuzzed, Messages, Value, impossible_value, instantiate, read_all, time,
};
use libfuzzer_sys::fuzz_target;
use std::cell::RefCell;
use std::sync::OnceLock;

#[derive(Arbitrary, Debug)]
struct Input {
    lqr: bool,
    blob: Blob,
    /// The step taken from an accepted state's time (capped at MAX_STEP).
    h: Value,
}

#[derive(Arbitrary, Debug)]
enum Blob {
    /// Arbitrary bytes, with their CRC-32 appended if `crc`.
    Raw { bytes: Vec<u8>, crc: bool },
    /// A genuine blob, edited, with its CRC-32 recomputed.
    Edited { base: u8, edits: Vec<Edit> },
}

#[derive(Arbitrary, Debug)]
enum Edit {
    Xor {
        at: u16,
        mask: u8,
    },
    /// Writes a float over the 8 bytes from `at`.
    Float {
        at: u16,
        value: Value,
    },
    Truncate {
        len: u16,
    },
    Insert {
        at: u16,
        bytes: Vec<u8>,
    },
    Remove {
        at: u16,
        n: u8,
    },
}

fn with_crc(mut body: Vec<u8>) -> Vec<u8> {
    let crc = crc32fast::hash(&body);
    body.extend_from_slice(&crc.to_le_bytes());
    body
}

impl Blob {
    fn bytes(&self, bases: &[Vec<u8>]) -> Vec<u8> {
        match self {
            Self::Raw { bytes, crc: false } => bytes.clone(),
            Self::Raw { bytes, crc: true } => with_crc(bytes.clone()),
            Self::Edited { base, edits } => {
                let blob = &bases[usize::from(*base) % bases.len()];
                let mut body = blob[..blob.len() - 4].to_vec();
                for edit in edits {
                    edit.apply(&mut body);
                }
                with_crc(body)
            }
        }
    }
}

impl Edit {
    fn apply(&self, body: &mut Vec<u8>) {
        let at = |at: u16, len: usize| usize::from(at) % len.max(1);
        match *self {
            Self::Xor { at: a, mask } if !body.is_empty() => {
                let k = at(a, body.len());
                body[k] ^= mask;
            }
            Self::Float { at: a, value } if body.len() >= 8 => {
                let k = at(a, body.len() - 7);
                body[k..k + 8].copy_from_slice(&value.of(None, -1.0, 1.0).to_le_bytes());
            }
            Self::Truncate { len } => body.truncate(usize::from(len)),
            Self::Insert { at: a, ref bytes } => {
                let k = at(a, body.len() + 1);
                body.splice(k..k, bytes.iter().copied());
            }
            Self::Remove { at: a, n } if !body.is_empty() => {
                let k = at(a, body.len());
                body.drain(k..(k + usize::from(n)).min(body.len()));
            }
            _ => {}
        }
    }
}

/// The time field of an accepted blob: after the magic, the version, the token and the two
/// state bytes.
fn time_field(blob: &[u8]) -> f64 {
    let token = u32::from_le_bytes(blob[9..13].try_into().unwrap()) as usize;
    let at = 13 + token + 2;
    f64::from_le_bytes(blob[at..at + 8].try_into().unwrap())
}

/// Genuine blobs of `M` in every FMI state, from instances set up by `setups`.
fn genuine<M: Model>(setups: &[(u32, f64)], enumerations: &[(u32, i64)]) -> Vec<Vec<u8>> {
    let messages = Messages::default();
    let mut blobs = Vec::new();
    let mut keep = |i: &mut Fuzzed<M>| {
        let saved = i.save().unwrap();
        blobs.push(i.serialize(&saved).unwrap());
    };
    keep(&mut instantiate::<M>(&messages));
    for &(vr, value) in enumerations {
        let mut i = instantiate::<M>(&messages);
        assert_eq!(i.set_int64(&[vr], &[value]), Status::Ok);
        i.enter_initialization_mode(None, 0.0, Some(10.0));
        keep(&mut i);
        i.exit_initialization_mode();
        for k in 0..20 {
            for &(vr, value) in setups {
                i.set_float64(&[vr], &[value * (1.0 + (k as f64).sin())]);
            }
            assert_eq!(i.do_step(time(k), 1e-3).0, Status::Ok);
        }
        keep(&mut i);
        assert_eq!(i.terminate(), Status::Ok);
        keep(&mut i);
    }
    blobs
}

fn plant_blobs() -> &'static [Vec<u8>] {
    static BLOBS: OnceLock<Vec<Vec<u8>>> = OnceLock::new();
    BLOBS.get_or_init(|| {
        let inputs = [
            (plant::U1, 0.4),
            (plant::U2, 0.2),
            (plant::EXTERNAL_MOMENT, 0.5),
        ];
        let choices = [
            (plant::FORMULATION_VR, 1),
            (plant::FORMULATION_VR, 2),
            (plant::FORMULATION_VR, 3),
            (plant::INITIALIZATION_VR, 1),
            (plant::INITIALIZATION_VR, 2),
        ];
        genuine::<PlantModel>(&inputs, &choices)
    })
}

fn lqr_blobs() -> &'static [Vec<u8>] {
    static BLOBS: OnceLock<Vec<Vec<u8>>> = OnceLock::new();
    BLOBS.get_or_init(|| {
        let signals: Vec<_> = (0..8).map(|k| (lqr::Y1 + k, 0.01 * f64::from(k))).collect();
        let strategies = [1, 2, 3].map(|s| (lqr::STRATEGY_VR, s));
        genuine::<LqrModel>(&signals, &strategies)
    })
}

/// The longest step from an accepted state: a crafted state may be stiff, and a long step
/// then costs the integrator's whole step budget.
const MAX_STEP: f64 = 0.01;

/// Steps of the good state the fixtures start each run from.
const GOOD_STEPS: usize = 3;

fn run<M: Model>(fixture: &mut Fixture<M>, input: &Input, bases: &[Vec<u8>]) {
    fixture.reset();
    let (i, messages) = (&mut fixture.instance, &fixture.messages);
    let blob = input.blob.bytes(bases);
    match i.deserialize(&blob) {
        Err(status) => {
            assert_eq!(status, Status::Error);
            assert!(messages.logged_since(0, Status::Error), "no message");
        }
        Ok(saved) => {
            assert_eq!(i.restore(&saved), Status::Ok);
            assert_eq!(
                impossible_value(i.model()),
                None,
                "an impossible value restored"
            );
            exercise(i, &blob, input.h);
        }
    }
    fixture.reset();
    let step = fixture.instance.do_step(time(GOOD_STEPS), 1e-3).0;
    assert_eq!(step, Status::Ok, "unusable after the blob");
}

/// A restored blob: it serializes to a blob that is accepted too, and the instance steps
/// from the blob's time and reads every variable.
fn exercise<M: Model>(i: &mut Fuzzed<M>, blob: &[u8], h: Value) {
    let saved = i.save().unwrap();
    let again = i.serialize(&saved).unwrap();
    assert!(i.deserialize(&again).is_ok(), "its own blob is refused");
    let h = match h.of(None, 0.0, MAX_STEP) {
        h if h > MAX_STEP => MAX_STEP,
        h => h,
    };
    assert_ne!(i.do_step(time_field(blob), h).0, Status::Fatal);
    read_all(i);
}

thread_local! {
    static PLANT: RefCell<Fixture<PlantModel>> = RefCell::new(Fixture::new(Some(GOOD_STEPS)));
    static LQR: RefCell<Fixture<LqrModel>> = RefCell::new(Fixture::new(Some(GOOD_STEPS)));
}

fuzz_target!(|input: Input| {
    if input.lqr {
        LQR.with_borrow_mut(|fixture| run(fixture, &input, lqr_blobs()));
    } else {
        PLANT.with_borrow_mut(|fixture| run(fixture, &input, plant_blobs()));
    }
});
