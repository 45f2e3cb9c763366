//! Text output without `core::fmt`: a line built in a fixed buffer from string slices,
//! unsigned decimals and the IEEE bits of floats in hex. `core::fmt` (its `Formatter`,
//! padding, `u64` division for decimals) would add about 4 KiB of flash to a firmware whose
//! budget is 64 KiB; this writer is a few hundred bytes.

/// Bytes a [`Line`] holds; what goes beyond is dropped (and `truncated` set).
pub const CAPACITY: usize = 256;

/// Powers of ten from `10^19` down, for decimals without division (`u64` division is a
/// software routine on the M4).
const POW10: [u64; 20] = {
    let mut p = [1u64; 20];
    let mut i = 19;
    while i > 0 {
        p[i - 1] = p[i] * 10;
        i -= 1;
    }
    p
};

/// A line of text being built (module docs).
pub struct Line {
    buf: [u8; CAPACITY],
    len: usize,
    /// Something did not fit.
    pub truncated: bool,
}

impl Default for Line {
    fn default() -> Self {
        Self::new()
    }
}

impl Line {
    /// An empty line.
    pub const fn new() -> Self {
        Self {
            buf: [0; CAPACITY],
            len: 0,
            truncated: false,
        }
    }

    /// Appends one byte.
    fn byte(&mut self, b: u8) {
        if self.len < CAPACITY {
            self.buf[self.len] = b;
            self.len += 1;
        } else {
            self.truncated = true;
        }
    }

    /// Appends `s`.
    #[inline(never)]
    pub fn str(&mut self, s: &str) -> &mut Self {
        for &b in s.as_bytes() {
            self.byte(b);
        }
        self
    }

    /// Appends `x` in decimal.
    #[inline(never)]
    pub fn dec(&mut self, mut x: u64) -> &mut Self {
        let mut started = false;
        for (i, &p) in POW10.iter().enumerate() {
            let mut digit = 0u8;
            while x >= p {
                x -= p;
                digit += 1;
            }
            if digit > 0 || started || i == POW10.len() - 1 {
                self.byte(b'0' + digit);
                started = true;
            }
        }
        self
    }

    /// Appends `0x` and the 16 hex digits of `x`'s IEEE 754 bits.
    #[inline(never)]
    pub fn bits(&mut self, x: f64) -> &mut Self {
        let b = x.to_bits();
        self.str("0x");
        for k in (0..16).rev() {
            let nibble = ((b >> (4 * k)) & 0xF) as u8;
            self.byte(if nibble < 10 {
                b'0' + nibble
            } else {
                b'a' + nibble - 10
            });
        }
        self
    }

    /// The text so far.
    pub fn as_bytes(&self) -> &[u8] {
        &self.buf[..self.len]
    }
}
