//! Sentence writers: no allocation, into a caller's buffer, checksum and `<CR><LF>` appended,
//! the 82-character limit enforced.
//!
//! | formatter | what | layout edition | module |
//! |---|---|---|---|
//! | RMC, GGA, GNS, VTG, HDT, THS, ROT | own ship (and emulated GNSS/gyro) | RMC, GNS: v4.11 (with navigational status); VTG: v2.3+; the rest unchanged since v2 | [`own_ship`] |
//! | VHW, VBW, RSA, RPM | emulated log, rudder and shaft sensors | VBW: v3.0+ (stern pairs); the rest unchanged since v2 | [`own_ship`] |
//! | ROR | rudder order | v3.0+ / IEC 61162-1 ed. 4+ (with command source location) | [`orders`] |
//! | PRC | propulsion (shaft) order | v4.0+ / IEC 61162-1 ed. 4+ | [`orders`] |
//! | TRC | bow-thruster order (D-NMEA-28) | v4.0+ / IEC 61162-1 ed. 4+ | [`orders`] |
//! | HTD | heading/track controller data | v3.0+ / IEC 61162-1 ed. 3+ | [`orders`] |
//! | ALF, ALC, ACN | bridge alert management | IEC 61162-1 ed. 5 (2016), NMEA 0183 v4.10+ (BAM, IMO MSC.302(87)) | [`alerts`] |
//!
//! The editions are recorded in D-NMEA-04. Every writer takes the same typed struct its parser
//! returns (for sensor sentences), so `parse(write(x)) ≈ x` within the written resolution
//! (tested by property tests).

pub mod alerts;
pub mod orders;
pub mod own_ship;
pub mod route;

use crate::checksum::{hex_digit, xor};
use crate::field::UtcTime;
use crate::sentence::{MAX_SENTENCE_LEN, Start, is_sentence_char};

/// Why a sentence could not be written.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum WriteError {
    /// The caller's buffer is too small for the sentence.
    BufferTooSmall,
    /// The sentence would exceed 82 characters.
    TooLong,
    /// A value to write is NaN or infinite (field number given).
    NotFinite(u8),
    /// A value is outside the range its field can hold (field number given).
    OutOfRange(u8),
    /// A text field holds a character that cannot be sent (field number given).
    InvalidText(u8),
    /// The talker identifier is not two upper-case letters or digits.
    BadTalker,
}

impl core::fmt::Display for WriteError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            WriteError::BufferTooSmall => f.write_str("output buffer too small"),
            WriteError::TooLong => f.write_str("sentence would exceed 82 characters"),
            WriteError::NotFinite(n) => write!(f, "field {n}: value is not finite"),
            WriteError::OutOfRange(n) => write!(f, "field {n}: value out of range"),
            WriteError::InvalidText(n) => {
                write!(f, "field {n}: character not allowed in a sentence")
            }
            WriteError::BadTalker => {
                f.write_str("talker identifier must be two upper-case letters or digits")
            }
        }
    }
}

impl core::error::Error for WriteError {}

/// Exact powers of ten for the fixed-point formatter.
const POW10_U64: [u64; 10] = [
    1,
    10,
    100,
    1_000,
    10_000,
    100_000,
    1_000_000,
    10_000_000,
    100_000_000,
    1_000_000_000,
];
/// Largest scaled value written (keeps every field far inside u64 and the 82-character limit).
const MAX_SCALED: f64 = 1e15;

/// A sentence under construction in a caller's buffer. Errors are sticky: after the first one
/// further writes do nothing and [`finish`](Self::finish) returns it.
#[derive(Debug)]
pub struct SentenceWriter<'a> {
    out: &'a mut [u8],
    len: usize,
    field: u8,
    error: Option<WriteError>,
}

impl<'a> SentenceWriter<'a> {
    /// Starts a talker sentence `$ttfff` in `out`.
    pub fn new(out: &'a mut [u8], start: Start, talker: [u8; 2], formatter: [u8; 3]) -> Self {
        let mut w = SentenceWriter {
            out,
            len: 0,
            field: 0,
            error: None,
        };
        if !talker
            .iter()
            .all(|b| b.is_ascii_uppercase() || b.is_ascii_digit())
        {
            w.error = Some(WriteError::BadTalker);
        }
        w.byte(start.byte());
        w.bytes(&talker);
        w.bytes(&formatter);
        w
    }

    fn byte(&mut self, b: u8) {
        if self.error.is_some() {
            return;
        }
        match self.out.get_mut(self.len) {
            Some(slot) => {
                *slot = b;
                self.len += 1;
            }
            None => self.error = Some(WriteError::BufferTooSmall),
        }
    }

    fn bytes(&mut self, bs: &[u8]) {
        for &b in bs {
            self.byte(b);
        }
    }

    /// Records an error (the first one wins).
    pub fn fail(&mut self, e: WriteError) {
        if self.error.is_none() {
            self.error = Some(e);
        }
    }

    /// Starts the next field (writes the `,`); returns its 1-based number.
    fn next_field(&mut self) -> u8 {
        self.byte(b',');
        self.field = self.field.saturating_add(1);
        self.field
    }

    /// A null field.
    pub fn null(&mut self) {
        self.next_field();
    }

    /// A single-character field.
    pub fn char(&mut self, c: u8) {
        let n = self.next_field();
        if !is_sentence_char(c) || c == b',' {
            self.fail(WriteError::InvalidText(n));
        }
        self.byte(c);
    }

    /// A text field (printable ASCII other than the reserved `$ ! * , \ ^ ~`).
    pub fn text(&mut self, t: &[u8]) {
        let n = self.next_field();
        if t.iter()
            .any(|&c| !is_sentence_char(c) || matches!(c, b',' | b'\\' | b'^' | b'~'))
        {
            self.fail(WriteError::InvalidText(n));
        }
        self.bytes(t);
    }

    fn digits(&mut self, mut v: u64, min_digits: usize) {
        let mut buf = [b'0'; 20];
        let mut i = buf.len();
        while v > 0 || buf.len() - i < min_digits.max(1) {
            i -= 1;
            if let Some(slot) = buf.get_mut(i) {
                *slot = b'0' + (v % 10) as u8;
            }
            v /= 10;
            if i == 0 {
                break;
            }
        }
        self.bytes(buf.get(i..).unwrap_or(&[]));
    }

    /// An unsigned integer with at least `min_digits` digits (leading zeros).
    pub fn uint(&mut self, v: u32, min_digits: usize) {
        self.next_field();
        self.digits(u64::from(v), min_digits.min(10));
    }

    /// An unsigned 64-bit integer field, at least `min_digits` digits (zero-padded).
    pub fn uint64(&mut self, v: u64, min_digits: usize) {
        self.next_field();
        self.digits(v, min_digits.min(20));
    }

    fn scaled(&mut self, v: f64, decimals: u8, n: u8) -> Option<(bool, u64)> {
        if !v.is_finite() {
            self.fail(WriteError::NotFinite(n));
            return None;
        }
        let pow = POW10_U64.get(usize::from(decimals)).copied().unwrap_or(1) as f64;
        let s = libm::round(libm::fabs(v) * pow);
        if s >= MAX_SCALED {
            self.fail(WriteError::OutOfRange(n));
            return None;
        }
        let m = s as u64;
        Some((v < 0.0 && m != 0, m))
    }

    fn fixed_body(&mut self, negative: bool, m: u64, decimals: u8, int_digits: usize) {
        let pow = POW10_U64.get(usize::from(decimals)).copied().unwrap_or(1);
        if negative {
            self.byte(b'-');
        }
        self.digits(m.checked_div(pow).unwrap_or(0), int_digits);
        if decimals > 0 {
            self.byte(b'.');
            self.digits(m.checked_rem(pow).unwrap_or(0), usize::from(decimals));
        }
    }

    /// A number with `decimals` digits after the point (rounded half away from zero; `-0`
    /// is written `0`).
    pub fn fixed(&mut self, v: f64, decimals: u8) {
        let n = self.next_field();
        if let Some((neg, m)) = self.scaled(v, decimals, n) {
            self.fixed_body(neg, m, decimals, 1);
        }
    }

    /// A number, or a null field for `None`.
    pub fn opt_fixed(&mut self, v: Option<f64>, decimals: u8) {
        match v {
            Some(v) => self.fixed(v, decimals),
            None => self.null(),
        }
    }

    /// A number that must be ≥ 0.
    pub fn unsigned_fixed(&mut self, v: f64, decimals: u8) {
        if v < 0.0 {
            let n = self.field.saturating_add(1);
            self.fail(WriteError::OutOfRange(n));
        }
        self.fixed(v, decimals);
    }

    /// A direction in degrees wrapped to [0, 360) after rounding, with `int_digits` leading
    /// digits (e.g. `005.3`).
    pub fn bearing_deg(&mut self, deg: f64, decimals: u8, int_digits: usize) {
        let n = self.next_field();
        if !deg.is_finite() {
            self.fail(WriteError::NotFinite(n));
            return;
        }
        let d = crate::units::wrap_360(deg);
        if let Some((_, mut m)) = self.scaled(d, decimals, n) {
            let full = 360 * POW10_U64.get(usize::from(decimals)).copied().unwrap_or(1);
            if m >= full {
                m -= full;
            }
            self.fixed_body(false, m, decimals, int_digits);
        }
    }

    /// Latitude (`ddmm.mmmmm`, N/S) or longitude (`dddmm.mmmmm`, E/W): two fields. Minutes are
    /// rounded in integer arithmetic, so 59.999995′ carries into the degrees.
    pub fn lat_lon(&mut self, deg: f64, is_latitude: bool, minute_decimals: u8) {
        let n = self.next_field();
        let (limit, deg_digits, pos, neg) = if is_latitude {
            (90.0, 2, b'N', b'S')
        } else {
            (180.0, 3, b'E', b'W')
        };
        if !deg.is_finite() {
            self.fail(WriteError::NotFinite(n));
        } else if libm::fabs(deg) > limit {
            self.fail(WriteError::OutOfRange(n));
        }
        let pow = POW10_U64
            .get(usize::from(minute_decimals))
            .copied()
            .unwrap_or(1);
        let total = if deg.is_finite() {
            libm::round(libm::fabs(deg) * 60.0 * pow as f64) as u64
        } else {
            0
        };
        let per_deg = 60 * pow;
        let whole = total.checked_div(per_deg).unwrap_or(0);
        let minutes = total.checked_rem(per_deg).unwrap_or(0);
        self.digits(whole, deg_digits);
        self.digits(minutes.checked_div(pow).unwrap_or(0), 2);
        if minute_decimals > 0 {
            self.byte(b'.');
            self.digits(
                minutes.checked_rem(pow).unwrap_or(0),
                usize::from(minute_decimals),
            );
        }
        self.next_field();
        self.byte(if deg < 0.0 && total != 0 { neg } else { pos });
    }

    /// UTC time `hhmmss.ss`, or null.
    pub fn time(&mut self, t: Option<UtcTime>) {
        self.next_field();
        if let Some(t) = t {
            let (h, m, s, ms) = t.hmsm();
            self.digits(u64::from(h), 2);
            self.digits(u64::from(m), 2);
            self.digits(u64::from(s), 2);
            self.byte(b'.');
            self.digits(u64::from(ms / 10), 2);
        }
    }

    /// Status `A` (true) / `V` (false).
    pub fn status(&mut self, valid: bool) {
        self.char(if valid { b'A' } else { b'V' });
    }

    /// Appends `*hh<CR><LF>`; returns the sentence length in bytes.
    pub fn finish(mut self) -> Result<usize, WriteError> {
        let body = self.out.get(1..self.len).unwrap_or(&[]);
        let c = xor(body);
        self.byte(b'*');
        self.byte(hex_digit(c >> 4));
        self.byte(hex_digit(c));
        self.byte(b'\r');
        self.byte(b'\n');
        if let Some(e) = self.error {
            return Err(e);
        }
        if self.len > MAX_SENTENCE_LEN {
            return Err(WriteError::TooLong);
        }
        Ok(self.len)
    }
}

/// A sentence that can be written.
pub trait Emit {
    /// Its formatter.
    const FORMATTER: [u8; 3];
    /// The start delimiter (`$` unless an encapsulation sentence).
    const START: Start = Start::Parametric;
    /// Writes the data fields.
    fn fields(&self, w: &mut SentenceWriter<'_>);
}

/// Writes `sentence` with talker `talker` into `out`; returns the number of bytes written
/// (`$` … `<CR><LF>`).
pub fn write<E: Emit>(talker: [u8; 2], sentence: &E, out: &mut [u8]) -> Result<usize, WriteError> {
    let mut w = SentenceWriter::new(out, E::START, talker, E::FORMATTER);
    sentence.fields(&mut w);
    w.finish()
}

/// Talker identifiers used by the autopilot's writers.
pub mod talker {
    /// Heading/track controller (autopilot), general.
    pub const AUTOPILOT: [u8; 2] = *b"AG";
    /// Global Positioning System receiver.
    pub const GPS: [u8; 2] = *b"GP";
    /// Global navigation satellite system (multi-constellation).
    pub const GNSS: [u8; 2] = *b"GN";
    /// North-seeking gyro.
    pub const GYRO: [u8; 2] = *b"HE";
    /// Rate-of-turn indicator.
    pub const RATE_OF_TURN: [u8; 2] = *b"TI";
    /// Doppler speed log.
    pub const DOPPLER_LOG: [u8; 2] = *b"VD";
    /// Integrated instrumentation.
    pub const INTEGRATED: [u8; 2] = *b"II";
    /// Engine room monitoring system.
    pub const ENGINE_ROOM: [u8; 2] = *b"ER";
}
