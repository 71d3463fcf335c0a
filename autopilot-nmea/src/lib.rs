//! `autopilot-nmea`: the autopilot's IEC 61162-1 (NMEA 0183) interface to the bridge.
//!
//! Sensors in, orders and alerts out, in the sentences of IEC 61162-1 ([IEC61162-1]; field
//! layouts per sentence in [`sentences`] and [`writer`], edition per sentence in
//! `docs/decisions/nmea.md`, D-NMEA-04):
//!
//! ```text
//!  bytes ─► SentenceReader ─► Sentence ─► parse(..) ─► Parsed ─► Aggregator ─► Measurement (core)
//!           ($/! start, *hh,   (talker,    (GGA RMC GNS VTG      (latest value,   (stale or
//!            82 chars, resync)  formatter,  HDT THS ROT VHW       receive time,    invalid → bit
//!                               fields)     VBW RSA RPM; ACN)     age limit)       cleared, NaN)
//!
//!  Command / own ship / alerts ─► writer::write(..) ─► bytes (ROR PRC TRC HTD ALF ALC ACN RMC GGA HDT VTG ROT)
//! ```
//!
//! Positions are WGS-84 latitude/longitude, converted to the core's local north/east frame by
//! [`geo::LocalFrame`] (f64 inside, error bound in its docs).
//!
//! **Time and memory.** No allocation, no recursion; every buffer is a fixed array (a sentence is
//! at most 82 bytes). Nothing panics: the crate denies `unwrap`, `expect`, `panic!` and slice
//! indexing outside tests, and the reader has been fuzzed (see `fuzz/`). Every malformed input is
//! a typed error ([`error::FrameError`], [`error::Reject`]) and is counted by reason.
//!
//! **Why its own reader** and not the `nmea` crate: D-NMEA-01 (the `nmea` 0.8 parser leaves 43
//! panicking branches in a Cortex-M4F build, so it fails the firmware's link-time panic-free
//! proof, and it lacks THS, ROT, VBW, RSA, RPM and every writer).
//!
//! # Example
//!
//! ```
//! use autopilot_nmea::reader::SentenceReader;
//! use autopilot_nmea::sentences::{parse, Parsed, Policy};
//!
//! let mut reader = SentenceReader::new();
//! let mut heading = None;
//! for &b in b"$HEHDT,274.07,T*19\r\n" {
//!     if let Some(Ok(sentence)) = reader.push(b) {
//!         if let Ok(Parsed::Hdt(hdt)) = parse(&sentence, &Policy::default()) {
//!             heading = Some(hdt.heading_rad);
//!         }
//!     }
//! }
//! let h = heading.ok_or("no heading")?;
//! assert!((h.to_degrees() - 274.07).abs() < 1e-3);
//! # Ok::<(), &str>(())
//! ```
//!
//! [IEC61162-1]: ../REFERENCES.md
#![no_std]
#![forbid(unsafe_code)]
#![cfg_attr(
    not(test),
    deny(
        clippy::unwrap_used,
        clippy::expect_used,
        clippy::panic,
        clippy::unreachable,
        clippy::todo,
        clippy::unimplemented,
        clippy::indexing_slicing
    )
)]

#[cfg(test)]
extern crate std;

pub mod aggregate;
pub mod bam;
pub mod checksum;
pub mod error;
pub mod field;
pub mod geo;
pub mod measurement;
pub mod node;
pub mod reader;
pub mod route_exchange;
pub mod sentence;
pub mod sentences;
pub mod units;
pub mod writer;
