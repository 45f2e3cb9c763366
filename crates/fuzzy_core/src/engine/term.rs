//! Input terms: fuzzylite 8's membership functions, with its class names, its parameter
//! orders and the optional height (a last, extra parameter, 1 when left out).

use super::error::EngineError;
use super::kernels as k;
use core::fmt;
use core::str::FromStr;

/// The kind of an input term, named as fuzzylite names the class (also its FLL keyword).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum TermKind {
    /// `Triangle left top right`
    Triangle,
    /// `Trapezoid bottom_left top_left top_right bottom_right`
    Trapezoid,
    /// `Rectangle start end`
    Rectangle,
    /// `Ramp start end` (increasing if `start < end`)
    Ramp,
    /// `Gaussian mean standard_deviation`
    Gaussian,
    /// `GaussianProduct mean_a sd_a mean_b sd_b`
    GaussianProduct,
    /// `Bell center width slope`
    Bell,
    /// `Sigmoid inflection slope`
    Sigmoid,
    /// `SigmoidDifference left rising falling right`
    SigmoidDifference,
    /// `SigmoidProduct left rising falling right`
    SigmoidProduct,
    /// `SShape start end`
    SShape,
    /// `ZShape start end`
    ZShape,
    /// `PiShape bottom_left top_left top_right bottom_right`
    PiShape,
    /// `Cosine center width`
    Cosine,
    /// `Spike center width`
    Spike,
    /// `Concave inflection end`
    Concave,
    /// `Binary start direction`
    Binary,
}

impl TermKind {
    /// Every kind, in declaration order.
    pub const ALL: [TermKind; 17] = [
        TermKind::Triangle,
        TermKind::Trapezoid,
        TermKind::Rectangle,
        TermKind::Ramp,
        TermKind::Gaussian,
        TermKind::GaussianProduct,
        TermKind::Bell,
        TermKind::Sigmoid,
        TermKind::SigmoidDifference,
        TermKind::SigmoidProduct,
        TermKind::SShape,
        TermKind::ZShape,
        TermKind::PiShape,
        TermKind::Cosine,
        TermKind::Spike,
        TermKind::Concave,
        TermKind::Binary,
    ];

    /// fuzzylite's class name (the FLL keyword).
    pub const fn name(self) -> &'static str {
        match self {
            TermKind::Triangle => "Triangle",
            TermKind::Trapezoid => "Trapezoid",
            TermKind::Rectangle => "Rectangle",
            TermKind::Ramp => "Ramp",
            TermKind::Gaussian => "Gaussian",
            TermKind::GaussianProduct => "GaussianProduct",
            TermKind::Bell => "Bell",
            TermKind::Sigmoid => "Sigmoid",
            TermKind::SigmoidDifference => "SigmoidDifference",
            TermKind::SigmoidProduct => "SigmoidProduct",
            TermKind::SShape => "SShape",
            TermKind::ZShape => "ZShape",
            TermKind::PiShape => "PiShape",
            TermKind::Cosine => "Cosine",
            TermKind::Spike => "Spike",
            TermKind::Concave => "Concave",
            TermKind::Binary => "Binary",
        }
    }

    /// Number of parameters, height excluded.
    pub const fn arity(self) -> usize {
        match self {
            TermKind::Triangle | TermKind::Bell => 3,
            TermKind::Trapezoid
            | TermKind::GaussianProduct
            | TermKind::SigmoidDifference
            | TermKind::SigmoidProduct
            | TermKind::PiShape => 4,
            _ => 2,
        }
    }

    /// The name of its function in `kernels.rs` (used by code export).
    pub const fn kernel(self) -> &'static str {
        match self {
            TermKind::Triangle => "triangle",
            TermKind::Trapezoid => "trapezoid",
            TermKind::Rectangle => "rectangle",
            TermKind::Ramp => "ramp",
            TermKind::Gaussian => "gaussian",
            TermKind::GaussianProduct => "gaussian_product",
            TermKind::Bell => "bell",
            TermKind::Sigmoid => "sigmoid",
            TermKind::SigmoidDifference => "sigmoid_difference",
            TermKind::SigmoidProduct => "sigmoid_product",
            TermKind::SShape => "s_shape",
            TermKind::ZShape => "z_shape",
            TermKind::PiShape => "pi_shape",
            TermKind::Cosine => "cosine",
            TermKind::Spike => "spike",
            TermKind::Concave => "concave",
            TermKind::Binary => "binary",
        }
    }
}

impl fmt::Display for TermKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for TermKind {
    type Err = ();
    /// The kind whose fuzzylite class name is exactly `s`.
    fn from_str(s: &str) -> Result<Self, ()> {
        TermKind::ALL.into_iter().find(|t| t.name() == s).ok_or(())
    }
}

/// One input term: its kind, its parameters (fuzzylite's order) and its height.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InputTerm {
    kind: TermKind,
    p: [f64; 4],
    height: f64,
}

impl InputTerm {
    /// A term from `kind.arity()` parameters in fuzzylite's order. NaN parameters are
    /// rejected (infinite ones are fine: fuzzylite gives `Triangle -inf ...` a meaning).
    pub fn new(kind: TermKind, params: &[f64], height: f64) -> Result<Self, EngineError> {
        if params.len() != kind.arity() {
            return Err(EngineError::invalid(format_args!(
                "{kind} takes {} parameters (or {} with the height), got {}",
                kind.arity(),
                kind.arity() + 1,
                params.len()
            )));
        }
        if params.iter().chain([&height]).any(|v| v.is_nan()) {
            return Err(EngineError::invalid(format_args!(
                "{kind}: parameters must not be NaN"
            )));
        }
        let mut p = [0.0; 4];
        p[..params.len()].copy_from_slice(params);
        Ok(InputTerm { kind, p, height })
    }

    /// Its kind.
    pub fn kind(&self) -> TermKind {
        self.kind
    }

    /// Its parameters in fuzzylite's order, height excluded.
    pub fn params(&self) -> &[f64] {
        &self.p[..self.kind.arity()]
    }

    /// Its height (1 unless given).
    pub fn height(&self) -> f64 {
        self.height
    }

    /// The membership degree of `x` (fuzzylite's formula; NaN for a NaN `x`).
    pub fn membership(&self, x: f64) -> f64 {
        let [a, b, c, d] = self.p;
        let h = self.height;
        match self.kind {
            TermKind::Triangle => k::triangle(x, a, b, c, h),
            TermKind::Trapezoid => k::trapezoid(x, a, b, c, d, h),
            TermKind::Rectangle => k::rectangle(x, a, b, h),
            TermKind::Ramp => k::ramp(x, a, b, h),
            TermKind::Gaussian => k::gaussian(x, a, b, h),
            TermKind::GaussianProduct => k::gaussian_product(x, a, b, c, d, h),
            TermKind::Bell => k::bell(x, a, b, c, h),
            TermKind::Sigmoid => k::sigmoid(x, a, b, h),
            TermKind::SigmoidDifference => k::sigmoid_difference(x, a, b, c, d, h),
            TermKind::SigmoidProduct => k::sigmoid_product(x, a, b, c, d, h),
            TermKind::SShape => k::s_shape(x, a, b, h),
            TermKind::ZShape => k::z_shape(x, a, b, h),
            TermKind::PiShape => k::pi_shape(x, a, b, c, d, h),
            TermKind::Cosine => k::cosine(x, a, b, h),
            TermKind::Spike => k::spike(x, a, b, h),
            TermKind::Concave => k::concave(x, a, b, h),
            TermKind::Binary => k::binary(x, a, b, h),
        }
    }
}

/// An output term of a Takagi-Sugeno output: a constant or a linear function of the
/// (range-clamped) inputs, fuzzylite's `Constant` and `Linear`.
#[derive(Clone, Debug, PartialEq)]
pub enum OutputTerm {
    /// `Constant value`
    Constant(f64),
    /// `Linear c_1 .. c_n [c_0]`: one coefficient per input, then the constant (0 when
    /// left out, as in fuzzylite; stored explicitly here).
    Linear {
        /// One per input.
        coefficients: alloc::vec::Vec<f64>,
        /// The constant term.
        constant: f64,
    },
}

impl OutputTerm {
    /// The term's value at the inputs `x` (fuzzylite: `sum(c_i x_i) + c_0`, summed left to
    /// right as numpy does for fewer than 9 inputs).
    #[inline]
    pub fn value(&self, x: &[f64]) -> f64 {
        match self {
            OutputTerm::Constant(v) => *v,
            OutputTerm::Linear {
                coefficients,
                constant,
            } => {
                let mut s = 0.0;
                for (i, (c, xi)) in coefficients.iter().zip(x).enumerate() {
                    s = if i == 0 { c * xi } else { s + c * xi };
                }
                s + constant
            }
        }
    }
}
