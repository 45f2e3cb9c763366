//! Engine 'four_by_three' exported by pyfuzzy (fuzzy_core::codegen): Takagi-Sugeno inference
//! with fuzzylite 8's semantics, `f64`, no_std, no heap, no unsafe.
//!
//! Use it as a module (`mod four_by_three;`) of any crate, `#![no_std]` included, and call
//! [`evaluate`]. Inputs: a, b, c, d. Outputs: y.
//! A NaN output means no rule fired and the output has no default.
//! Length: generated straight-line code (one statement per rule); regenerate it
//! from the engine rather than editing it.
#![allow(unused_mut, unused_parens, unused_assignments, unused_variables, dead_code, clippy::all)]

/// The float type.
pub type F = f64;
/// Number of inputs.
pub const N_INPUTS: usize = 4;
/// Number of outputs.
pub const N_OUTPUTS: usize = 1;
/// Input names, in the order of `evaluate`'s argument.
pub const INPUT_NAMES: [&str; 4] = ["a", "b", "c", "d"];
/// Output names, in the order of `evaluate`'s result.
pub const OUTPUT_NAMES: [&str; 1] = ["y"];

/// Evaluates the engine at `x` (one value per input).
pub fn evaluate(x: [F; 4]) -> [F; 1] {
    match fast(x) {
        Some(y) => y,
        None => exact(x),
    }
}

/// `evaluate` when every activation is finite (see `exact`), else `None`.
#[inline(always)]
fn fast(x: [F; 4]) -> Option<[F; 1]> {
    use kernels::*;
    let mut out: [F; 1] = [0.0; 1];
    let mut x0: F = clip(x[0], (-1.0 as F), 1.0 as F);
    let mut x1: F = clip(x[1], (-1.0 as F), 1.0 as F);
    let mut x2: F = clip(x[2], (-1.0 as F), 1.0 as F);
    let mut x3: F = clip(x[3], (-1.0 as F), 1.0 as F);
    let mut m0_0: F = triangle(x0, (-2.0 as F), (-1.0 as F), 0.0 as F, 1.0 as F);
    let mut m0_1: F = triangle(x0, (-1.0 as F), 0.0 as F, 1.0 as F, 1.0 as F);
    let mut m0_2: F = triangle(x0, 0.0 as F, 1.0 as F, 2.0 as F, 1.0 as F);
    let mut m1_0: F = triangle(x1, (-2.0 as F), (-1.0 as F), 0.0 as F, 1.0 as F);
    let mut m1_1: F = triangle(x1, (-1.0 as F), 0.0 as F, 1.0 as F, 1.0 as F);
    let mut m1_2: F = triangle(x1, 0.0 as F, 1.0 as F, 2.0 as F, 1.0 as F);
    let mut m2_0: F = triangle(x2, (-2.0 as F), (-1.0 as F), 0.0 as F, 1.0 as F);
    let mut m2_1: F = triangle(x2, (-1.0 as F), 0.0 as F, 1.0 as F, 1.0 as F);
    let mut m2_2: F = triangle(x2, 0.0 as F, 1.0 as F, 2.0 as F, 1.0 as F);
    let mut m3_0: F = triangle(x3, (-2.0 as F), (-1.0 as F), 0.0 as F, 1.0 as F);
    let mut m3_1: F = triangle(x3, (-1.0 as F), 0.0 as F, 1.0 as F, 1.0 as F);
    let mut m3_2: F = triangle(x3, 0.0 as F, 1.0 as F, 2.0 as F, 1.0 as F);
    let mut w: F = 0.0 as F;
    let mut chk0: F = 0.0 as F;
    let mut chk1: F = 0.0 as F;
    let mut chk2: F = 0.0 as F;
    let mut chk3: F = 0.0 as F;
    let mut chk4: F = 0.0 as F;
    let mut chk5: F = 0.0 as F;
    let mut chk6: F = 0.0 as F;
    let mut chk7: F = 0.0 as F;
    // block 0, rule 0
    let mut c0_0: F = algebraic_product(m0_0, m1_0);
    let mut c0_1: F = algebraic_product(c0_0, m2_0);
    let mut c0_2: F = algebraic_product(c0_1, m3_0);
    w = 1.0 as F * c0_2;
    let mut g0_0: F = w;
    // block 0, rule 1
    let mut c0_3: F = algebraic_product(c0_1, m3_1);
    w = 1.0 as F * c0_3;
    let mut g0_1: F = w;
    // block 0, rule 2
    let mut c0_4: F = algebraic_product(c0_1, m3_2);
    w = 1.0 as F * c0_4;
    let mut g0_2: F = w;
    // block 0, rule 3
    let mut c0_5: F = algebraic_product(c0_0, m2_1);
    let mut c0_6: F = algebraic_product(c0_5, m3_0);
    w = 1.0 as F * c0_6;
    g0_1 = g0_1 + w;
    // block 0, rule 4
    let mut c0_7: F = algebraic_product(c0_5, m3_1);
    w = 1.0 as F * c0_7;
    g0_2 = g0_2 + w;
    // block 0, rule 5
    let mut c0_8: F = algebraic_product(c0_5, m3_2);
    w = 1.0 as F * c0_8;
    let mut g0_3: F = w;
    // block 0, rule 6
    let mut c0_9: F = algebraic_product(c0_0, m2_2);
    let mut c0_10: F = algebraic_product(c0_9, m3_0);
    w = 1.0 as F * c0_10;
    g0_2 = g0_2 + w;
    // block 0, rule 7
    let mut c0_11: F = algebraic_product(c0_9, m3_1);
    w = 1.0 as F * c0_11;
    g0_3 = g0_3 + w;
    // block 0, rule 8
    let mut c0_12: F = algebraic_product(c0_9, m3_2);
    w = 1.0 as F * c0_12;
    let mut g0_4: F = w;
    // block 0, rule 9
    let mut c0_13: F = algebraic_product(m0_0, m1_1);
    let mut c0_14: F = algebraic_product(c0_13, m2_0);
    let mut c0_15: F = algebraic_product(c0_14, m3_0);
    w = 1.0 as F * c0_15;
    g0_1 = g0_1 + w;
    // block 0, rule 10
    let mut c0_16: F = algebraic_product(c0_14, m3_1);
    w = 1.0 as F * c0_16;
    g0_2 = g0_2 + w;
    // block 0, rule 11
    let mut c0_17: F = algebraic_product(c0_14, m3_2);
    w = 1.0 as F * c0_17;
    g0_3 = g0_3 + w;
    // block 0, rule 12
    let mut c0_18: F = algebraic_product(c0_13, m2_1);
    let mut c0_19: F = algebraic_product(c0_18, m3_0);
    w = 1.0 as F * c0_19;
    g0_2 = g0_2 + w;
    // block 0, rule 13
    let mut c0_20: F = algebraic_product(c0_18, m3_1);
    w = 1.0 as F * c0_20;
    g0_3 = g0_3 + w;
    // block 0, rule 14
    let mut c0_21: F = algebraic_product(c0_18, m3_2);
    w = 1.0 as F * c0_21;
    g0_4 = g0_4 + w;
    // block 0, rule 15
    let mut c0_22: F = algebraic_product(c0_13, m2_2);
    let mut c0_23: F = algebraic_product(c0_22, m3_0);
    w = 1.0 as F * c0_23;
    g0_3 = g0_3 + w;
    // block 0, rule 16
    let mut c0_24: F = algebraic_product(c0_22, m3_1);
    w = 1.0 as F * c0_24;
    g0_4 = g0_4 + w;
    // block 0, rule 17
    let mut c0_25: F = algebraic_product(c0_22, m3_2);
    w = 1.0 as F * c0_25;
    let mut g0_5: F = w;
    // block 0, rule 18
    let mut c0_26: F = algebraic_product(m0_0, m1_2);
    let mut c0_27: F = algebraic_product(c0_26, m2_0);
    let mut c0_28: F = algebraic_product(c0_27, m3_0);
    w = 1.0 as F * c0_28;
    g0_2 = g0_2 + w;
    // block 0, rule 19
    let mut c0_29: F = algebraic_product(c0_27, m3_1);
    w = 1.0 as F * c0_29;
    g0_3 = g0_3 + w;
    // block 0, rule 20
    let mut c0_30: F = algebraic_product(c0_27, m3_2);
    w = 1.0 as F * c0_30;
    g0_4 = g0_4 + w;
    // block 0, rule 21
    let mut c0_31: F = algebraic_product(c0_26, m2_1);
    let mut c0_32: F = algebraic_product(c0_31, m3_0);
    w = 1.0 as F * c0_32;
    g0_3 = g0_3 + w;
    // block 0, rule 22
    let mut c0_33: F = algebraic_product(c0_31, m3_1);
    w = 1.0 as F * c0_33;
    g0_4 = g0_4 + w;
    // block 0, rule 23
    let mut c0_34: F = algebraic_product(c0_31, m3_2);
    w = 1.0 as F * c0_34;
    g0_5 = g0_5 + w;
    // block 0, rule 24
    let mut c0_35: F = algebraic_product(c0_26, m2_2);
    let mut c0_36: F = algebraic_product(c0_35, m3_0);
    w = 1.0 as F * c0_36;
    g0_4 = g0_4 + w;
    // block 0, rule 25
    let mut c0_37: F = algebraic_product(c0_35, m3_1);
    w = 1.0 as F * c0_37;
    g0_5 = g0_5 + w;
    // block 0, rule 26
    let mut c0_38: F = algebraic_product(c0_35, m3_2);
    w = 1.0 as F * c0_38;
    let mut g0_6: F = w;
    // block 0, rule 27
    let mut c0_39: F = algebraic_product(m0_1, m1_0);
    let mut c0_40: F = algebraic_product(c0_39, m2_0);
    let mut c0_41: F = algebraic_product(c0_40, m3_0);
    w = 1.0 as F * c0_41;
    g0_1 = g0_1 + w;
    // block 0, rule 28
    let mut c0_42: F = algebraic_product(c0_40, m3_1);
    w = 1.0 as F * c0_42;
    g0_2 = g0_2 + w;
    // block 0, rule 29
    let mut c0_43: F = algebraic_product(c0_40, m3_2);
    w = 1.0 as F * c0_43;
    g0_3 = g0_3 + w;
    // block 0, rule 30
    let mut c0_44: F = algebraic_product(c0_39, m2_1);
    let mut c0_45: F = algebraic_product(c0_44, m3_0);
    w = 1.0 as F * c0_45;
    g0_2 = g0_2 + w;
    // block 0, rule 31
    let mut c0_46: F = algebraic_product(c0_44, m3_1);
    w = 1.0 as F * c0_46;
    g0_3 = g0_3 + w;
    // block 0, rule 32
    let mut c0_47: F = algebraic_product(c0_44, m3_2);
    w = 1.0 as F * c0_47;
    g0_4 = g0_4 + w;
    // block 0, rule 33
    let mut c0_48: F = algebraic_product(c0_39, m2_2);
    let mut c0_49: F = algebraic_product(c0_48, m3_0);
    w = 1.0 as F * c0_49;
    g0_3 = g0_3 + w;
    // block 0, rule 34
    let mut c0_50: F = algebraic_product(c0_48, m3_1);
    w = 1.0 as F * c0_50;
    g0_4 = g0_4 + w;
    // block 0, rule 35
    let mut c0_51: F = algebraic_product(c0_48, m3_2);
    w = 1.0 as F * c0_51;
    g0_5 = g0_5 + w;
    // block 0, rule 36
    let mut c0_52: F = algebraic_product(m0_1, m1_1);
    let mut c0_53: F = algebraic_product(c0_52, m2_0);
    let mut c0_54: F = algebraic_product(c0_53, m3_0);
    w = 1.0 as F * c0_54;
    g0_2 = g0_2 + w;
    // block 0, rule 37
    let mut c0_55: F = algebraic_product(c0_53, m3_1);
    w = 1.0 as F * c0_55;
    g0_3 = g0_3 + w;
    // block 0, rule 38
    let mut c0_56: F = algebraic_product(c0_53, m3_2);
    w = 1.0 as F * c0_56;
    g0_4 = g0_4 + w;
    // block 0, rule 39
    let mut c0_57: F = algebraic_product(c0_52, m2_1);
    let mut c0_58: F = algebraic_product(c0_57, m3_0);
    w = 1.0 as F * c0_58;
    g0_3 = g0_3 + w;
    // block 0, rule 40
    let mut c0_59: F = algebraic_product(c0_57, m3_1);
    w = 1.0 as F * c0_59;
    g0_4 = g0_4 + w;
    // block 0, rule 41
    let mut c0_60: F = algebraic_product(c0_57, m3_2);
    w = 1.0 as F * c0_60;
    g0_5 = g0_5 + w;
    // block 0, rule 42
    let mut c0_61: F = algebraic_product(c0_52, m2_2);
    let mut c0_62: F = algebraic_product(c0_61, m3_0);
    w = 1.0 as F * c0_62;
    g0_4 = g0_4 + w;
    // block 0, rule 43
    let mut c0_63: F = algebraic_product(c0_61, m3_1);
    w = 1.0 as F * c0_63;
    g0_5 = g0_5 + w;
    // block 0, rule 44
    let mut c0_64: F = algebraic_product(c0_61, m3_2);
    w = 1.0 as F * c0_64;
    g0_6 = g0_6 + w;
    // block 0, rule 45
    let mut c0_65: F = algebraic_product(m0_1, m1_2);
    let mut c0_66: F = algebraic_product(c0_65, m2_0);
    let mut c0_67: F = algebraic_product(c0_66, m3_0);
    w = 1.0 as F * c0_67;
    g0_3 = g0_3 + w;
    // block 0, rule 46
    let mut c0_68: F = algebraic_product(c0_66, m3_1);
    w = 1.0 as F * c0_68;
    g0_4 = g0_4 + w;
    // block 0, rule 47
    let mut c0_69: F = algebraic_product(c0_66, m3_2);
    w = 1.0 as F * c0_69;
    g0_5 = g0_5 + w;
    // block 0, rule 48
    let mut c0_70: F = algebraic_product(c0_65, m2_1);
    let mut c0_71: F = algebraic_product(c0_70, m3_0);
    w = 1.0 as F * c0_71;
    g0_4 = g0_4 + w;
    // block 0, rule 49
    let mut c0_72: F = algebraic_product(c0_70, m3_1);
    w = 1.0 as F * c0_72;
    g0_5 = g0_5 + w;
    // block 0, rule 50
    let mut c0_73: F = algebraic_product(c0_70, m3_2);
    w = 1.0 as F * c0_73;
    g0_6 = g0_6 + w;
    // block 0, rule 51
    let mut c0_74: F = algebraic_product(c0_65, m2_2);
    let mut c0_75: F = algebraic_product(c0_74, m3_0);
    w = 1.0 as F * c0_75;
    g0_5 = g0_5 + w;
    // block 0, rule 52
    let mut c0_76: F = algebraic_product(c0_74, m3_1);
    w = 1.0 as F * c0_76;
    g0_6 = g0_6 + w;
    // block 0, rule 53
    let mut c0_77: F = algebraic_product(c0_74, m3_2);
    w = 1.0 as F * c0_77;
    let mut g0_7: F = w;
    // block 0, rule 54
    let mut c0_78: F = algebraic_product(m0_2, m1_0);
    let mut c0_79: F = algebraic_product(c0_78, m2_0);
    let mut c0_80: F = algebraic_product(c0_79, m3_0);
    w = 1.0 as F * c0_80;
    g0_2 = g0_2 + w;
    // block 0, rule 55
    let mut c0_81: F = algebraic_product(c0_79, m3_1);
    w = 1.0 as F * c0_81;
    g0_3 = g0_3 + w;
    // block 0, rule 56
    let mut c0_82: F = algebraic_product(c0_79, m3_2);
    w = 1.0 as F * c0_82;
    g0_4 = g0_4 + w;
    // block 0, rule 57
    let mut c0_83: F = algebraic_product(c0_78, m2_1);
    let mut c0_84: F = algebraic_product(c0_83, m3_0);
    w = 1.0 as F * c0_84;
    g0_3 = g0_3 + w;
    // block 0, rule 58
    let mut c0_85: F = algebraic_product(c0_83, m3_1);
    w = 1.0 as F * c0_85;
    g0_4 = g0_4 + w;
    // block 0, rule 59
    let mut c0_86: F = algebraic_product(c0_83, m3_2);
    w = 1.0 as F * c0_86;
    g0_5 = g0_5 + w;
    // block 0, rule 60
    let mut c0_87: F = algebraic_product(c0_78, m2_2);
    let mut c0_88: F = algebraic_product(c0_87, m3_0);
    w = 1.0 as F * c0_88;
    g0_4 = g0_4 + w;
    // block 0, rule 61
    let mut c0_89: F = algebraic_product(c0_87, m3_1);
    w = 1.0 as F * c0_89;
    g0_5 = g0_5 + w;
    // block 0, rule 62
    let mut c0_90: F = algebraic_product(c0_87, m3_2);
    w = 1.0 as F * c0_90;
    g0_6 = g0_6 + w;
    // block 0, rule 63
    let mut c0_91: F = algebraic_product(m0_2, m1_1);
    let mut c0_92: F = algebraic_product(c0_91, m2_0);
    let mut c0_93: F = algebraic_product(c0_92, m3_0);
    w = 1.0 as F * c0_93;
    g0_3 = g0_3 + w;
    // block 0, rule 64
    let mut c0_94: F = algebraic_product(c0_92, m3_1);
    w = 1.0 as F * c0_94;
    g0_4 = g0_4 + w;
    // block 0, rule 65
    let mut c0_95: F = algebraic_product(c0_92, m3_2);
    w = 1.0 as F * c0_95;
    g0_5 = g0_5 + w;
    // block 0, rule 66
    let mut c0_96: F = algebraic_product(c0_91, m2_1);
    let mut c0_97: F = algebraic_product(c0_96, m3_0);
    w = 1.0 as F * c0_97;
    g0_4 = g0_4 + w;
    // block 0, rule 67
    let mut c0_98: F = algebraic_product(c0_96, m3_1);
    w = 1.0 as F * c0_98;
    g0_5 = g0_5 + w;
    // block 0, rule 68
    let mut c0_99: F = algebraic_product(c0_96, m3_2);
    w = 1.0 as F * c0_99;
    g0_6 = g0_6 + w;
    // block 0, rule 69
    let mut c0_100: F = algebraic_product(c0_91, m2_2);
    let mut c0_101: F = algebraic_product(c0_100, m3_0);
    w = 1.0 as F * c0_101;
    g0_5 = g0_5 + w;
    // block 0, rule 70
    let mut c0_102: F = algebraic_product(c0_100, m3_1);
    w = 1.0 as F * c0_102;
    g0_6 = g0_6 + w;
    // block 0, rule 71
    let mut c0_103: F = algebraic_product(c0_100, m3_2);
    w = 1.0 as F * c0_103;
    g0_7 = g0_7 + w;
    // block 0, rule 72
    let mut c0_104: F = algebraic_product(m0_2, m1_2);
    let mut c0_105: F = algebraic_product(c0_104, m2_0);
    let mut c0_106: F = algebraic_product(c0_105, m3_0);
    w = 1.0 as F * c0_106;
    g0_4 = g0_4 + w;
    // block 0, rule 73
    let mut c0_107: F = algebraic_product(c0_105, m3_1);
    w = 1.0 as F * c0_107;
    g0_5 = g0_5 + w;
    // block 0, rule 74
    let mut c0_108: F = algebraic_product(c0_105, m3_2);
    w = 1.0 as F * c0_108;
    g0_6 = g0_6 + w;
    // block 0, rule 75
    let mut c0_109: F = algebraic_product(c0_104, m2_1);
    let mut c0_110: F = algebraic_product(c0_109, m3_0);
    w = 1.0 as F * c0_110;
    g0_5 = g0_5 + w;
    // block 0, rule 76
    let mut c0_111: F = algebraic_product(c0_109, m3_1);
    w = 1.0 as F * c0_111;
    g0_6 = g0_6 + w;
    // block 0, rule 77
    let mut c0_112: F = algebraic_product(c0_109, m3_2);
    w = 1.0 as F * c0_112;
    g0_7 = g0_7 + w;
    // block 0, rule 78
    let mut c0_113: F = algebraic_product(c0_104, m2_2);
    let mut c0_114: F = algebraic_product(c0_113, m3_0);
    w = 1.0 as F * c0_114;
    g0_6 = g0_6 + w;
    // block 0, rule 79
    let mut c0_115: F = algebraic_product(c0_113, m3_1);
    w = 1.0 as F * c0_115;
    g0_7 = g0_7 + w;
    // block 0, rule 80
    let mut c0_116: F = algebraic_product(c0_113, m3_2);
    w = 1.0 as F * c0_116;
    let mut g0_8: F = w;
    chk0 += g0_0 - g0_0;
    chk1 += g0_1 - g0_1;
    chk2 += g0_2 - g0_2;
    chk3 += g0_3 - g0_3;
    chk4 += g0_4 - g0_4;
    chk5 += g0_5 - g0_5;
    chk6 += g0_6 - g0_6;
    chk7 += g0_7 - g0_7;
    chk0 += g0_8 - g0_8;
    if (!((((chk0 + chk1) + (chk2 + chk3)) + ((chk4 + chk5) + (chk6 + chk7))) == 0.0 as F)) { return None; }
    // output 0: y
    {
        let mut ws: F = 0.0 as F;
        let mut sw: F = 0.0 as F;
        ws += g0_0 * (-4.0 as F);
        sw += g0_0;
        ws += g0_1 * (-3.0 as F);
        sw += g0_1;
        ws += g0_2 * (-2.0 as F);
        sw += g0_2;
        ws += g0_3 * (-1.0 as F);
        sw += g0_3;
        ws += g0_4 * 0.0 as F;
        sw += g0_4;
        ws += g0_5 * 1.0 as F;
        sw += g0_5;
        ws += g0_6 * 2.0 as F;
        sw += g0_6;
        ws += g0_7 * 3.0 as F;
        sw += g0_7;
        ws += g0_8 * 4.0 as F;
        sw += g0_8;
        let mut v: F = weighted_average(ws, sw);
        if (v.is_nan()) { v = 0.0 as F; }
        out[0] = v;
    }
    Some(out)
}

/// `evaluate` with fuzzylite's `nan_to_num` of every activation (NaN inputs...).
#[inline(never)]
fn exact(x: [F; 4]) -> [F; 1] {
    use kernels::*;
    let mut out: [F; 1] = [0.0; 1];
    let mut x0: F = clip(x[0], (-1.0 as F), 1.0 as F);
    let mut x1: F = clip(x[1], (-1.0 as F), 1.0 as F);
    let mut x2: F = clip(x[2], (-1.0 as F), 1.0 as F);
    let mut x3: F = clip(x[3], (-1.0 as F), 1.0 as F);
    let mut m0_0: F = triangle(x0, (-2.0 as F), (-1.0 as F), 0.0 as F, 1.0 as F);
    let mut m0_1: F = triangle(x0, (-1.0 as F), 0.0 as F, 1.0 as F, 1.0 as F);
    let mut m0_2: F = triangle(x0, 0.0 as F, 1.0 as F, 2.0 as F, 1.0 as F);
    let mut m1_0: F = triangle(x1, (-2.0 as F), (-1.0 as F), 0.0 as F, 1.0 as F);
    let mut m1_1: F = triangle(x1, (-1.0 as F), 0.0 as F, 1.0 as F, 1.0 as F);
    let mut m1_2: F = triangle(x1, 0.0 as F, 1.0 as F, 2.0 as F, 1.0 as F);
    let mut m2_0: F = triangle(x2, (-2.0 as F), (-1.0 as F), 0.0 as F, 1.0 as F);
    let mut m2_1: F = triangle(x2, (-1.0 as F), 0.0 as F, 1.0 as F, 1.0 as F);
    let mut m2_2: F = triangle(x2, 0.0 as F, 1.0 as F, 2.0 as F, 1.0 as F);
    let mut m3_0: F = triangle(x3, (-2.0 as F), (-1.0 as F), 0.0 as F, 1.0 as F);
    let mut m3_1: F = triangle(x3, (-1.0 as F), 0.0 as F, 1.0 as F, 1.0 as F);
    let mut m3_2: F = triangle(x3, 0.0 as F, 1.0 as F, 2.0 as F, 1.0 as F);
    let mut w: F = 0.0 as F;
    // block 0, rule 0
    let mut c0_0: F = algebraic_product(m0_0, m1_0);
    let mut c0_1: F = algebraic_product(c0_0, m2_0);
    let mut c0_2: F = algebraic_product(c0_1, m3_0);
    w = 1.0 as F * c0_2;
    let mut g0_0: F = activation(w);
    // block 0, rule 1
    let mut c0_3: F = algebraic_product(c0_1, m3_1);
    w = 1.0 as F * c0_3;
    let mut g0_1: F = activation(w);
    // block 0, rule 2
    let mut c0_4: F = algebraic_product(c0_1, m3_2);
    w = 1.0 as F * c0_4;
    let mut g0_2: F = activation(w);
    // block 0, rule 3
    let mut c0_5: F = algebraic_product(c0_0, m2_1);
    let mut c0_6: F = algebraic_product(c0_5, m3_0);
    w = 1.0 as F * c0_6;
    g0_1 = activation(g0_1 + activation(w));
    // block 0, rule 4
    let mut c0_7: F = algebraic_product(c0_5, m3_1);
    w = 1.0 as F * c0_7;
    g0_2 = activation(g0_2 + activation(w));
    // block 0, rule 5
    let mut c0_8: F = algebraic_product(c0_5, m3_2);
    w = 1.0 as F * c0_8;
    let mut g0_3: F = activation(w);
    // block 0, rule 6
    let mut c0_9: F = algebraic_product(c0_0, m2_2);
    let mut c0_10: F = algebraic_product(c0_9, m3_0);
    w = 1.0 as F * c0_10;
    g0_2 = activation(g0_2 + activation(w));
    // block 0, rule 7
    let mut c0_11: F = algebraic_product(c0_9, m3_1);
    w = 1.0 as F * c0_11;
    g0_3 = activation(g0_3 + activation(w));
    // block 0, rule 8
    let mut c0_12: F = algebraic_product(c0_9, m3_2);
    w = 1.0 as F * c0_12;
    let mut g0_4: F = activation(w);
    // block 0, rule 9
    let mut c0_13: F = algebraic_product(m0_0, m1_1);
    let mut c0_14: F = algebraic_product(c0_13, m2_0);
    let mut c0_15: F = algebraic_product(c0_14, m3_0);
    w = 1.0 as F * c0_15;
    g0_1 = activation(g0_1 + activation(w));
    // block 0, rule 10
    let mut c0_16: F = algebraic_product(c0_14, m3_1);
    w = 1.0 as F * c0_16;
    g0_2 = activation(g0_2 + activation(w));
    // block 0, rule 11
    let mut c0_17: F = algebraic_product(c0_14, m3_2);
    w = 1.0 as F * c0_17;
    g0_3 = activation(g0_3 + activation(w));
    // block 0, rule 12
    let mut c0_18: F = algebraic_product(c0_13, m2_1);
    let mut c0_19: F = algebraic_product(c0_18, m3_0);
    w = 1.0 as F * c0_19;
    g0_2 = activation(g0_2 + activation(w));
    // block 0, rule 13
    let mut c0_20: F = algebraic_product(c0_18, m3_1);
    w = 1.0 as F * c0_20;
    g0_3 = activation(g0_3 + activation(w));
    // block 0, rule 14
    let mut c0_21: F = algebraic_product(c0_18, m3_2);
    w = 1.0 as F * c0_21;
    g0_4 = activation(g0_4 + activation(w));
    // block 0, rule 15
    let mut c0_22: F = algebraic_product(c0_13, m2_2);
    let mut c0_23: F = algebraic_product(c0_22, m3_0);
    w = 1.0 as F * c0_23;
    g0_3 = activation(g0_3 + activation(w));
    // block 0, rule 16
    let mut c0_24: F = algebraic_product(c0_22, m3_1);
    w = 1.0 as F * c0_24;
    g0_4 = activation(g0_4 + activation(w));
    // block 0, rule 17
    let mut c0_25: F = algebraic_product(c0_22, m3_2);
    w = 1.0 as F * c0_25;
    let mut g0_5: F = activation(w);
    // block 0, rule 18
    let mut c0_26: F = algebraic_product(m0_0, m1_2);
    let mut c0_27: F = algebraic_product(c0_26, m2_0);
    let mut c0_28: F = algebraic_product(c0_27, m3_0);
    w = 1.0 as F * c0_28;
    g0_2 = activation(g0_2 + activation(w));
    // block 0, rule 19
    let mut c0_29: F = algebraic_product(c0_27, m3_1);
    w = 1.0 as F * c0_29;
    g0_3 = activation(g0_3 + activation(w));
    // block 0, rule 20
    let mut c0_30: F = algebraic_product(c0_27, m3_2);
    w = 1.0 as F * c0_30;
    g0_4 = activation(g0_4 + activation(w));
    // block 0, rule 21
    let mut c0_31: F = algebraic_product(c0_26, m2_1);
    let mut c0_32: F = algebraic_product(c0_31, m3_0);
    w = 1.0 as F * c0_32;
    g0_3 = activation(g0_3 + activation(w));
    // block 0, rule 22
    let mut c0_33: F = algebraic_product(c0_31, m3_1);
    w = 1.0 as F * c0_33;
    g0_4 = activation(g0_4 + activation(w));
    // block 0, rule 23
    let mut c0_34: F = algebraic_product(c0_31, m3_2);
    w = 1.0 as F * c0_34;
    g0_5 = activation(g0_5 + activation(w));
    // block 0, rule 24
    let mut c0_35: F = algebraic_product(c0_26, m2_2);
    let mut c0_36: F = algebraic_product(c0_35, m3_0);
    w = 1.0 as F * c0_36;
    g0_4 = activation(g0_4 + activation(w));
    // block 0, rule 25
    let mut c0_37: F = algebraic_product(c0_35, m3_1);
    w = 1.0 as F * c0_37;
    g0_5 = activation(g0_5 + activation(w));
    // block 0, rule 26
    let mut c0_38: F = algebraic_product(c0_35, m3_2);
    w = 1.0 as F * c0_38;
    let mut g0_6: F = activation(w);
    // block 0, rule 27
    let mut c0_39: F = algebraic_product(m0_1, m1_0);
    let mut c0_40: F = algebraic_product(c0_39, m2_0);
    let mut c0_41: F = algebraic_product(c0_40, m3_0);
    w = 1.0 as F * c0_41;
    g0_1 = activation(g0_1 + activation(w));
    // block 0, rule 28
    let mut c0_42: F = algebraic_product(c0_40, m3_1);
    w = 1.0 as F * c0_42;
    g0_2 = activation(g0_2 + activation(w));
    // block 0, rule 29
    let mut c0_43: F = algebraic_product(c0_40, m3_2);
    w = 1.0 as F * c0_43;
    g0_3 = activation(g0_3 + activation(w));
    // block 0, rule 30
    let mut c0_44: F = algebraic_product(c0_39, m2_1);
    let mut c0_45: F = algebraic_product(c0_44, m3_0);
    w = 1.0 as F * c0_45;
    g0_2 = activation(g0_2 + activation(w));
    // block 0, rule 31
    let mut c0_46: F = algebraic_product(c0_44, m3_1);
    w = 1.0 as F * c0_46;
    g0_3 = activation(g0_3 + activation(w));
    // block 0, rule 32
    let mut c0_47: F = algebraic_product(c0_44, m3_2);
    w = 1.0 as F * c0_47;
    g0_4 = activation(g0_4 + activation(w));
    // block 0, rule 33
    let mut c0_48: F = algebraic_product(c0_39, m2_2);
    let mut c0_49: F = algebraic_product(c0_48, m3_0);
    w = 1.0 as F * c0_49;
    g0_3 = activation(g0_3 + activation(w));
    // block 0, rule 34
    let mut c0_50: F = algebraic_product(c0_48, m3_1);
    w = 1.0 as F * c0_50;
    g0_4 = activation(g0_4 + activation(w));
    // block 0, rule 35
    let mut c0_51: F = algebraic_product(c0_48, m3_2);
    w = 1.0 as F * c0_51;
    g0_5 = activation(g0_5 + activation(w));
    // block 0, rule 36
    let mut c0_52: F = algebraic_product(m0_1, m1_1);
    let mut c0_53: F = algebraic_product(c0_52, m2_0);
    let mut c0_54: F = algebraic_product(c0_53, m3_0);
    w = 1.0 as F * c0_54;
    g0_2 = activation(g0_2 + activation(w));
    // block 0, rule 37
    let mut c0_55: F = algebraic_product(c0_53, m3_1);
    w = 1.0 as F * c0_55;
    g0_3 = activation(g0_3 + activation(w));
    // block 0, rule 38
    let mut c0_56: F = algebraic_product(c0_53, m3_2);
    w = 1.0 as F * c0_56;
    g0_4 = activation(g0_4 + activation(w));
    // block 0, rule 39
    let mut c0_57: F = algebraic_product(c0_52, m2_1);
    let mut c0_58: F = algebraic_product(c0_57, m3_0);
    w = 1.0 as F * c0_58;
    g0_3 = activation(g0_3 + activation(w));
    // block 0, rule 40
    let mut c0_59: F = algebraic_product(c0_57, m3_1);
    w = 1.0 as F * c0_59;
    g0_4 = activation(g0_4 + activation(w));
    // block 0, rule 41
    let mut c0_60: F = algebraic_product(c0_57, m3_2);
    w = 1.0 as F * c0_60;
    g0_5 = activation(g0_5 + activation(w));
    // block 0, rule 42
    let mut c0_61: F = algebraic_product(c0_52, m2_2);
    let mut c0_62: F = algebraic_product(c0_61, m3_0);
    w = 1.0 as F * c0_62;
    g0_4 = activation(g0_4 + activation(w));
    // block 0, rule 43
    let mut c0_63: F = algebraic_product(c0_61, m3_1);
    w = 1.0 as F * c0_63;
    g0_5 = activation(g0_5 + activation(w));
    // block 0, rule 44
    let mut c0_64: F = algebraic_product(c0_61, m3_2);
    w = 1.0 as F * c0_64;
    g0_6 = activation(g0_6 + activation(w));
    // block 0, rule 45
    let mut c0_65: F = algebraic_product(m0_1, m1_2);
    let mut c0_66: F = algebraic_product(c0_65, m2_0);
    let mut c0_67: F = algebraic_product(c0_66, m3_0);
    w = 1.0 as F * c0_67;
    g0_3 = activation(g0_3 + activation(w));
    // block 0, rule 46
    let mut c0_68: F = algebraic_product(c0_66, m3_1);
    w = 1.0 as F * c0_68;
    g0_4 = activation(g0_4 + activation(w));
    // block 0, rule 47
    let mut c0_69: F = algebraic_product(c0_66, m3_2);
    w = 1.0 as F * c0_69;
    g0_5 = activation(g0_5 + activation(w));
    // block 0, rule 48
    let mut c0_70: F = algebraic_product(c0_65, m2_1);
    let mut c0_71: F = algebraic_product(c0_70, m3_0);
    w = 1.0 as F * c0_71;
    g0_4 = activation(g0_4 + activation(w));
    // block 0, rule 49
    let mut c0_72: F = algebraic_product(c0_70, m3_1);
    w = 1.0 as F * c0_72;
    g0_5 = activation(g0_5 + activation(w));
    // block 0, rule 50
    let mut c0_73: F = algebraic_product(c0_70, m3_2);
    w = 1.0 as F * c0_73;
    g0_6 = activation(g0_6 + activation(w));
    // block 0, rule 51
    let mut c0_74: F = algebraic_product(c0_65, m2_2);
    let mut c0_75: F = algebraic_product(c0_74, m3_0);
    w = 1.0 as F * c0_75;
    g0_5 = activation(g0_5 + activation(w));
    // block 0, rule 52
    let mut c0_76: F = algebraic_product(c0_74, m3_1);
    w = 1.0 as F * c0_76;
    g0_6 = activation(g0_6 + activation(w));
    // block 0, rule 53
    let mut c0_77: F = algebraic_product(c0_74, m3_2);
    w = 1.0 as F * c0_77;
    let mut g0_7: F = activation(w);
    // block 0, rule 54
    let mut c0_78: F = algebraic_product(m0_2, m1_0);
    let mut c0_79: F = algebraic_product(c0_78, m2_0);
    let mut c0_80: F = algebraic_product(c0_79, m3_0);
    w = 1.0 as F * c0_80;
    g0_2 = activation(g0_2 + activation(w));
    // block 0, rule 55
    let mut c0_81: F = algebraic_product(c0_79, m3_1);
    w = 1.0 as F * c0_81;
    g0_3 = activation(g0_3 + activation(w));
    // block 0, rule 56
    let mut c0_82: F = algebraic_product(c0_79, m3_2);
    w = 1.0 as F * c0_82;
    g0_4 = activation(g0_4 + activation(w));
    // block 0, rule 57
    let mut c0_83: F = algebraic_product(c0_78, m2_1);
    let mut c0_84: F = algebraic_product(c0_83, m3_0);
    w = 1.0 as F * c0_84;
    g0_3 = activation(g0_3 + activation(w));
    // block 0, rule 58
    let mut c0_85: F = algebraic_product(c0_83, m3_1);
    w = 1.0 as F * c0_85;
    g0_4 = activation(g0_4 + activation(w));
    // block 0, rule 59
    let mut c0_86: F = algebraic_product(c0_83, m3_2);
    w = 1.0 as F * c0_86;
    g0_5 = activation(g0_5 + activation(w));
    // block 0, rule 60
    let mut c0_87: F = algebraic_product(c0_78, m2_2);
    let mut c0_88: F = algebraic_product(c0_87, m3_0);
    w = 1.0 as F * c0_88;
    g0_4 = activation(g0_4 + activation(w));
    // block 0, rule 61
    let mut c0_89: F = algebraic_product(c0_87, m3_1);
    w = 1.0 as F * c0_89;
    g0_5 = activation(g0_5 + activation(w));
    // block 0, rule 62
    let mut c0_90: F = algebraic_product(c0_87, m3_2);
    w = 1.0 as F * c0_90;
    g0_6 = activation(g0_6 + activation(w));
    // block 0, rule 63
    let mut c0_91: F = algebraic_product(m0_2, m1_1);
    let mut c0_92: F = algebraic_product(c0_91, m2_0);
    let mut c0_93: F = algebraic_product(c0_92, m3_0);
    w = 1.0 as F * c0_93;
    g0_3 = activation(g0_3 + activation(w));
    // block 0, rule 64
    let mut c0_94: F = algebraic_product(c0_92, m3_1);
    w = 1.0 as F * c0_94;
    g0_4 = activation(g0_4 + activation(w));
    // block 0, rule 65
    let mut c0_95: F = algebraic_product(c0_92, m3_2);
    w = 1.0 as F * c0_95;
    g0_5 = activation(g0_5 + activation(w));
    // block 0, rule 66
    let mut c0_96: F = algebraic_product(c0_91, m2_1);
    let mut c0_97: F = algebraic_product(c0_96, m3_0);
    w = 1.0 as F * c0_97;
    g0_4 = activation(g0_4 + activation(w));
    // block 0, rule 67
    let mut c0_98: F = algebraic_product(c0_96, m3_1);
    w = 1.0 as F * c0_98;
    g0_5 = activation(g0_5 + activation(w));
    // block 0, rule 68
    let mut c0_99: F = algebraic_product(c0_96, m3_2);
    w = 1.0 as F * c0_99;
    g0_6 = activation(g0_6 + activation(w));
    // block 0, rule 69
    let mut c0_100: F = algebraic_product(c0_91, m2_2);
    let mut c0_101: F = algebraic_product(c0_100, m3_0);
    w = 1.0 as F * c0_101;
    g0_5 = activation(g0_5 + activation(w));
    // block 0, rule 70
    let mut c0_102: F = algebraic_product(c0_100, m3_1);
    w = 1.0 as F * c0_102;
    g0_6 = activation(g0_6 + activation(w));
    // block 0, rule 71
    let mut c0_103: F = algebraic_product(c0_100, m3_2);
    w = 1.0 as F * c0_103;
    g0_7 = activation(g0_7 + activation(w));
    // block 0, rule 72
    let mut c0_104: F = algebraic_product(m0_2, m1_2);
    let mut c0_105: F = algebraic_product(c0_104, m2_0);
    let mut c0_106: F = algebraic_product(c0_105, m3_0);
    w = 1.0 as F * c0_106;
    g0_4 = activation(g0_4 + activation(w));
    // block 0, rule 73
    let mut c0_107: F = algebraic_product(c0_105, m3_1);
    w = 1.0 as F * c0_107;
    g0_5 = activation(g0_5 + activation(w));
    // block 0, rule 74
    let mut c0_108: F = algebraic_product(c0_105, m3_2);
    w = 1.0 as F * c0_108;
    g0_6 = activation(g0_6 + activation(w));
    // block 0, rule 75
    let mut c0_109: F = algebraic_product(c0_104, m2_1);
    let mut c0_110: F = algebraic_product(c0_109, m3_0);
    w = 1.0 as F * c0_110;
    g0_5 = activation(g0_5 + activation(w));
    // block 0, rule 76
    let mut c0_111: F = algebraic_product(c0_109, m3_1);
    w = 1.0 as F * c0_111;
    g0_6 = activation(g0_6 + activation(w));
    // block 0, rule 77
    let mut c0_112: F = algebraic_product(c0_109, m3_2);
    w = 1.0 as F * c0_112;
    g0_7 = activation(g0_7 + activation(w));
    // block 0, rule 78
    let mut c0_113: F = algebraic_product(c0_104, m2_2);
    let mut c0_114: F = algebraic_product(c0_113, m3_0);
    w = 1.0 as F * c0_114;
    g0_6 = activation(g0_6 + activation(w));
    // block 0, rule 79
    let mut c0_115: F = algebraic_product(c0_113, m3_1);
    w = 1.0 as F * c0_115;
    g0_7 = activation(g0_7 + activation(w));
    // block 0, rule 80
    let mut c0_116: F = algebraic_product(c0_113, m3_2);
    w = 1.0 as F * c0_116;
    let mut g0_8: F = activation(w);
    // output 0: y
    {
        let mut ws: F = 0.0 as F;
        let mut sw: F = 0.0 as F;
        ws += g0_0 * (-4.0 as F);
        sw += g0_0;
        ws += g0_1 * (-3.0 as F);
        sw += g0_1;
        ws += g0_2 * (-2.0 as F);
        sw += g0_2;
        ws += g0_3 * (-1.0 as F);
        sw += g0_3;
        ws += g0_4 * 0.0 as F;
        sw += g0_4;
        ws += g0_5 * 1.0 as F;
        sw += g0_5;
        ws += g0_6 * 2.0 as F;
        sw += g0_6;
        ws += g0_7 * 3.0 as F;
        sw += g0_7;
        ws += g0_8 * 4.0 as F;
        sw += g0_8;
        let mut v: F = weighted_average(ws, sw);
        if (v.is_nan()) { v = 0.0 as F; }
        out[0] = v;
    }
    out
}

#[rustfmt::skip]
mod math {
//! `exp`, `ln`, `pow`, `cos` and `sqrt` on `f64` in plain `core` arithmetic (no `libm`, no `std`).
//!
//! The general engine uses these, and code export  copies this file verbatim
//! into every exported module, so the exported code computes the very same bits as the engine
//! on any target without a math library. Rust never contracts `a * b + c` into an FMA, so the
//! results do not depend on the target either.
//!
//! Accuracy (checked against the platform's `libm` in the tests): `exp`, `ln` and `cos` are
//! the classic fdlibm/musl algorithms (within 1 ulp); `pow(x, y)` for `x >= 0` is
//! `exp(y ln x)` (relative error about `|y ln x|` ulp, well below 1e-12 for membership
//! degrees); `sqrt` is Newton's iteration (within 1 ulp). `cos` reduces by multiples of
//! pi/2 with a two-part constant: accurate for `|x| < 1e5` (fuzzylite's Cosine only calls it
//! in `[-pi, pi]`).
//!
//! This file must stay self-contained: nothing from the crate, only `core`.
#![allow(
    clippy::excessive_precision,
    clippy::unreadable_literal,
    clippy::approx_constant
)]

/// `2^k` for `k` in `-1022..=1023` (normal powers of two).
#[inline(always)]
fn pow2(k: i32) -> f64 {
    f64::from_bits(((0x3ff + k) as u64) << 52)
}

/// `y * 2^k` (musl's scalbn).
fn scalbn(mut y: f64, mut k: i32) -> f64 {
    if k > 1023 {
        y *= pow2(1023);
        k -= 1023;
        if k > 1023 {
            y *= pow2(1023);
            k -= 1023;
            if k > 1023 {
                k = 1023;
            }
        }
    } else if k < -1022 {
        // 2^-1022 * 2^53: keeps the scaling exact until the last step.
        y *= pow2(-1022) * pow2(53);
        k += 1022 - 53;
        if k < -1022 {
            y *= pow2(-1022) * pow2(53);
            k += 1022 - 53;
            if k < -1022 {
                k = -1022;
            }
        }
    }
    y * pow2(k)
}

/// `e^x` (fdlibm/musl `exp`).
pub fn exp(x: f64) -> f64 {
    const LN2HI: f64 = 6.93147180369123816490e-01;
    const LN2LO: f64 = 1.90821492927058770002e-10;
    const INVLN2: f64 = 1.44269504088896338700e+00;
    const P1: f64 = 1.66666666666666019037e-01;
    const P2: f64 = -2.77777777770155933842e-03;
    const P3: f64 = 6.61375632143793436117e-05;
    const P4: f64 = -1.65339022054652515390e-06;
    const P5: f64 = 4.13813679705723846039e-08;
    let bits = x.to_bits();
    let sign = (bits >> 63) as i32;
    let hx = ((bits >> 32) as u32) & 0x7fff_ffff;
    if hx >= 0x4086_232b {
        if x.is_nan() {
            return x;
        }
        if x > 709.782712893383973096 {
            return x * pow2(1023);
        }
        if x < -745.13321910194110842 {
            return 0.0;
        }
    }
    let (hi, lo, k);
    let mut r = x;
    if hx > 0x3fd6_2e42 {
        if hx >= 0x3ff0_a2b2 {
            let half = if sign == 0 { 0.5 } else { -0.5 };
            k = (INVLN2 * x + half) as i32;
        } else {
            k = 1 - sign - sign;
        }
        hi = x - k as f64 * LN2HI;
        lo = k as f64 * LN2LO;
        r = hi - lo;
    } else if hx > 0x3e30_0000 {
        k = 0;
        hi = x;
        lo = 0.0;
    } else {
        return 1.0 + x;
    }
    let xx = r * r;
    let c = r - xx * (P1 + xx * (P2 + xx * (P3 + xx * (P4 + xx * P5))));
    let y = 1.0 + (r * c / (2.0 - c) - lo + hi);
    if k == 0 {
        y
    } else {
        scalbn(y, k)
    }
}

/// Natural logarithm (fdlibm/musl `log`): NaN for `x < 0`, `-inf` at zero.
pub fn ln(x: f64) -> f64 {
    const LN2_HI: f64 = 6.93147180369123816490e-01;
    const LN2_LO: f64 = 1.90821492927058770002e-10;
    const LG1: f64 = 6.666666666666735130e-01;
    const LG2: f64 = 3.999999999940941908e-01;
    const LG3: f64 = 2.857142874366239149e-01;
    const LG4: f64 = 2.222219843214978396e-01;
    const LG5: f64 = 1.818357216161805012e-01;
    const LG6: f64 = 1.531383769920937332e-01;
    const LG7: f64 = 1.479819860511658591e-01;
    let mut x = x;
    let mut ui = x.to_bits();
    let mut hx = (ui >> 32) as u32;
    let mut k: i32 = 0;
    if hx < 0x0010_0000 || (hx >> 31) != 0 {
        if ui << 1 == 0 {
            return f64::NEG_INFINITY;
        }
        if (hx >> 31) != 0 {
            return f64::NAN;
        }
        k -= 54;
        x *= pow2(54);
        ui = x.to_bits();
        hx = (ui >> 32) as u32;
    } else if hx >= 0x7ff0_0000 {
        return x;
    } else if hx == 0x3ff0_0000 && ui << 32 == 0 {
        return 0.0;
    }
    hx = hx.wrapping_add(0x3ff0_0000 - 0x3fe6_a09e);
    k += (hx >> 20) as i32 - 0x3ff;
    hx = (hx & 0x000f_ffff) + 0x3fe6_a09e;
    ui = ((hx as u64) << 32) | (ui & 0xffff_ffff);
    x = f64::from_bits(ui);
    let f = x - 1.0;
    let hfsq = 0.5 * f * f;
    let s = f / (2.0 + f);
    let z = s * s;
    let w = z * z;
    let t1 = w * (LG2 + w * (LG4 + w * LG6));
    let t2 = z * (LG1 + w * (LG3 + w * (LG5 + w * LG7)));
    let r = t2 + t1;
    let dk = k as f64;
    s * (hfsq + r) + dk * LN2_LO - hfsq + f + dk * LN2_HI
}

/// `x^y` for `x >= 0` (NaN for `x < 0` unless `y == 0`; `0^0 = 1` as in C).
pub fn pow(x: f64, y: f64) -> f64 {
    if y == 0.0 {
        return 1.0;
    }
    if x.is_nan() || y.is_nan() {
        return f64::NAN;
    }
    if x == 0.0 {
        return if y > 0.0 { 0.0 } else { f64::INFINITY };
    }
    if x == 1.0 {
        return 1.0;
    }
    if y == 1.0 {
        return x;
    }
    if y == 2.0 {
        return x * x;
    }
    exp(y * ln(x))
}

/// `cos(x)` (musl's kernels after a reduction by multiples of pi/2).
pub fn cos(x: f64) -> f64 {
    const PIO2_1: f64 = 1.57079632673412561417e+00;
    const PIO2_1T: f64 = 6.07710050650619224932e-11;
    const INVPIO2: f64 = 6.36619772367581382433e-01;
    if !x.is_finite() {
        return f64::NAN;
    }
    let fnum = {
        let t = x * INVPIO2;
        // round half away from zero without libm
        let r = (if t < 0.0 { t - 0.5 } else { t + 0.5 }) as i64;
        r as f64
    };
    let n = fnum as i64;
    let r = (x - fnum * PIO2_1) - fnum * PIO2_1T;
    match n.rem_euclid(4) {
        0 => kcos(r),
        1 => -ksin(r),
        2 => -kcos(r),
        _ => ksin(r),
    }
}

fn kcos(x: f64) -> f64 {
    const C1: f64 = 4.16666666666666019037e-02;
    const C2: f64 = -1.38888888888741095749e-03;
    const C3: f64 = 2.48015872894767294178e-05;
    const C4: f64 = -2.75573143513906633035e-07;
    const C5: f64 = 2.08757232129817482790e-09;
    const C6: f64 = -1.13596475577881948265e-11;
    let z = x * x;
    let w = z * z;
    let r = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
    let hz = 0.5 * z;
    let w = 1.0 - hz;
    w + (((1.0 - w) - hz) + z * r)
}

fn ksin(x: f64) -> f64 {
    const S1: f64 = -1.66666666666666324348e-01;
    const S2: f64 = 8.33333333332248946124e-03;
    const S3: f64 = -1.98412698298579493134e-04;
    const S4: f64 = 2.75573137070700676789e-06;
    const S5: f64 = -2.50507602534068634195e-08;
    const S6: f64 = 1.58969099521155010221e-10;
    let z = x * x;
    let w = z * z;
    let r = S2 + z * (S3 + z * S4) + z * w * (S5 + z * S6);
    let v = z * x;
    x + v * (S1 + z * r)
}

/// Square root: NaN for `x < 0`, exact at 0 and `+inf`.
pub fn sqrt(x: f64) -> f64 {
    if x.is_nan() || x < 0.0 {
        return f64::NAN;
    }
    if x == 0.0 || x == f64::INFINITY {
        return x;
    }
    // Scale subnormals and tiny numbers into the normal range (by an even power of two).
    let (m, scale) = if x < pow2(-1000) {
        (x * pow2(200), pow2(-100))
    } else if x > pow2(1000) {
        (x * pow2(-200), pow2(100))
    } else {
        (x, 1.0)
    };
    let mut y = f64::from_bits((m.to_bits() >> 1) + 0x1ff8_0000_0000_0000);
    for _ in 0..6 {
        y = 0.5 * (y + m / y);
    }
    // Newton's iterate is within an ulp or so: keep the neighbour whose square is closest.
    let err = |v: f64| {
        let d = v * v - m;
        if d < 0.0 {
            -d
        } else {
            d
        }
    };
    let below = f64::from_bits(y.to_bits() - 1);
    let above = f64::from_bits(y.to_bits() + 1);
    if err(below) < err(y) {
        y = below;
    } else if err(above) < err(y) {
        y = above;
    }
    y * scale
}
}

#[rustfmt::skip]
mod kernels {
//! The scalar formulas of the general engine: fuzzylite 8's membership functions, hedges,
//! T-norms and S-norms, written exactly as pyfuzzylite 8 computes them (same operations in
//! the same order, numpy's NaN rules: `np.minimum`/`np.maximum` propagate NaN, a NaN
//! comparison is false, a NaN input gives a NaN membership).
//!
//! The engine calls these functions, and code export  copies this file
//! verbatim next to `math` into every exported module, which is what makes the
//! exported f64 code bit-identical to the engine. For an `f32` export the line
//! `pub type F = f64;` is rewritten to `f32` (the transcendental functions then still
//! run in f64 and round once).
//!
//! This file must stay self-contained: only `core` and `super::math`.
#![allow(clippy::unnecessary_cast, clippy::too_many_arguments, missing_docs)]

use super::math;

/// The float type of the formulas.
pub type F = f64;

const INF: F = F::INFINITY;
const NAN: F = F::NAN;

#[inline(always)]
fn exp(x: F) -> F {
    math::exp(x as f64) as F
}
#[inline(always)]
fn cos(x: F) -> F {
    math::cos(x as f64) as F
}
#[inline(always)]
fn powf(x: F, y: F) -> F {
    math::pow(x as f64, y as f64) as F
}
#[inline(always)]
fn sqrt(x: F) -> F {
    math::sqrt(x as f64) as F
}
#[inline(always)]
pub fn abs(x: F) -> F {
    if x.is_sign_negative() {
        -x
    } else {
        x
    }
}
/// `np.minimum`: NaN if either is NaN.
#[inline(always)]
pub fn nmin(a: F, b: F) -> F {
    if a.is_nan() || b.is_nan() {
        NAN
    } else if a < b {
        a
    } else {
        b
    }
}
/// `np.maximum`: NaN if either is NaN.
#[inline(always)]
pub fn nmax(a: F, b: F) -> F {
    if a.is_nan() || b.is_nan() {
        NAN
    } else if a > b {
        a
    } else {
        b
    }
}
/// `np.clip(x, lo, hi)` = `min(max(x, lo), hi)` for non-NaN bounds: NaN stays NaN (it
/// fails both comparisons), and `lo > hi` gives `hi` as numpy does.
#[inline(always)]
pub fn clip(x: F, lo: F, hi: F) -> F {
    let y = if x < lo { lo } else { x };
    if y > hi {
        hi
    } else {
        y
    }
}
/// `h * where(isnan(x), nan, 1) * y` for the common case.
#[inline(always)]
fn scaled(x: F, h: F, y: F) -> F {
    if x.is_nan() {
        NAN
    } else {
        h * y
    }
}

// ---- membership functions (fuzzylite 8 parameter order, height last) ----

pub fn triangle(x: F, a: F, b: F, c: F, h: F) -> F {
    // fuzzylite's nested `where`, with both slopes computed first so that the choice
    // compiles to selects: below `b` the rising slope, above it the falling one, 1 at
    // `b` (and on the flat side of an infinite vertex), 0 outside `[a, c]`. A NaN `x`
    // fails every comparison and lands on `(c - x) / (c - b)`, which is NaN, as in
    // fuzzylite; so does `h * y`.
    let rise = (x - a) / (b - a);
    let fall = (c - x) / (c - b);
    let slope = if x < b { rise } else { fall };
    let one = x == b || (a == -INF && x < b) || (c == INF && x > b);
    let y = if one { 1.0 } else { slope };
    let y = if x < a || x > c { 0.0 } else { y };
    h * y
}

pub fn trapezoid(x: F, a: F, b: F, c: F, d: F, h: F) -> F {
    // As `triangle`: a NaN `x` lands on the falling slope (NaN); between `b` and `c` the
    // top (1), where the slope chosen would be the falling one and is overridden.
    let rise = (x - a) / (b - a);
    let fall = (d - x) / (d - c);
    let slope = if x < b { rise } else { fall };
    let one = (b <= x && x <= c) || (a == -INF && x < b) || (d == INF && x > c);
    let y = if one { 1.0 } else { slope };
    let y = if x < a || x > d { 0.0 } else { y };
    h * y
}

pub fn rectangle(x: F, start: F, end: F, h: F) -> F {
    let s = if start < end { start } else { end };
    let e = if start > end { start } else { end };
    scaled(x, h, if s <= x && x <= e { 1.0 } else { 0.0 })
}

pub fn ramp(x: F, s: F, e: F, h: F) -> F {
    let increasing = s < e;
    let decreasing = s > e;
    if x.is_nan() || increasing == decreasing {
        return NAN;
    }
    let y = if increasing && e > x && x > s {
        (x - s) / (e - s)
    } else if decreasing && e < x && x < s {
        (s - x) / (s - e)
    } else if (increasing && x >= e) || (decreasing && x <= e) {
        1.0
    } else {
        0.0
    };
    h * y
}

pub fn gaussian(x: F, mean: F, sd: F, h: F) -> F {
    let d = x - mean;
    scaled(x, h, exp(-(d * d) / (2.0 * (sd * sd))))
}

pub fn gaussian_product(x: F, ma: F, sa: F, mb: F, sb: F, h: F) -> F {
    if x.is_nan() {
        return NAN;
    }
    let a = if x < ma {
        gaussian(x, ma, sa, 1.0)
    } else {
        1.0
    };
    let b = if x > mb {
        gaussian(x, mb, sb, 1.0)
    } else {
        1.0
    };
    h * a * b
}

pub fn bell(x: F, center: F, width: F, slope: F, h: F) -> F {
    scaled(
        x,
        h,
        1.0 / (1.0 + powf(abs((x - center) / width), 2.0 * slope)),
    )
}

pub fn sigmoid(x: F, inflection: F, slope: F, h: F) -> F {
    if x.is_nan() {
        return NAN;
    }
    h / (1.0 + exp(-slope * (x - inflection)))
}

pub fn sigmoid_difference(x: F, left: F, rising: F, falling: F, right: F, h: F) -> F {
    let a = sigmoid(x, left, rising, 1.0);
    let b = sigmoid(x, right, falling, 1.0);
    scaled(x, h, abs(a - b))
}

pub fn sigmoid_product(x: F, left: F, rising: F, falling: F, right: F, h: F) -> F {
    let a = sigmoid(x, left, rising, 1.0);
    let b = sigmoid(x, right, falling, 1.0);
    scaled(x, h, a * b)
}

fn s_curve(x: F, s: F, e: F) -> F {
    if x <= s {
        0.0
    } else if x <= 0.5 * (s + e) {
        let t = (x - s) / (e - s);
        2.0 * (t * t)
    } else if x < e {
        let t = (x - e) / (e - s);
        1.0 - 2.0 * (t * t)
    } else {
        1.0
    }
}

fn z_curve(x: F, s: F, e: F) -> F {
    if x <= s {
        1.0
    } else if x < 0.5 * (s + e) {
        let t = (x - s) / (e - s);
        1.0 - 2.0 * (t * t)
    } else if x < e {
        let t = (x - e) / (e - s);
        2.0 * (t * t)
    } else {
        0.0
    }
}

pub fn s_shape(x: F, start: F, end: F, h: F) -> F {
    scaled(x, h, s_curve(x, start, end))
}

pub fn z_shape(x: F, start: F, end: F, h: F) -> F {
    scaled(x, h, z_curve(x, start, end))
}

pub fn pi_shape(x: F, bl: F, tl: F, tr: F, br: F, h: F) -> F {
    if x.is_nan() {
        return NAN;
    }
    h * s_curve(x, bl, tl) * z_curve(x, tr, br)
}

pub fn cosine(x: F, center: F, width: F, h: F) -> F {
    let within = x >= center - 0.5 * width && x <= center + 0.5 * width;
    let y = if x.is_finite() && within {
        0.5 * (1.0 + cos(2.0 / width * core::f64::consts::PI as F * (x - center)))
    } else {
        0.0
    };
    scaled(x, h, y)
}

pub fn spike(x: F, center: F, width: F, h: F) -> F {
    scaled(x, h, exp(-abs(10.0 / width * (x - center))))
}

pub fn concave(x: F, i: F, e: F, h: F) -> F {
    let y = if i <= e && x < e {
        (e - i) / (2.0 * e - i - x)
    } else if i >= e && x > e {
        (i - e) / (i - 2.0 * e + x)
    } else {
        1.0
    };
    scaled(x, h, y)
}

pub fn binary(x: F, start: F, direction: F, h: F) -> F {
    let right = direction > start && x >= start;
    let left = direction < start && x <= start;
    scaled(x, h, if right || left { 1.0 } else { 0.0 })
}

// ---- hedges ----

pub fn very(x: F) -> F {
    x * x
}
pub fn somewhat(x: F) -> F {
    sqrt(x)
}
pub fn extremely(x: F) -> F {
    if x <= 0.5 {
        2.0 * (x * x)
    } else {
        let t = 1.0 - x;
        1.0 - 2.0 * (t * t)
    }
}
pub fn seldom(x: F) -> F {
    if x <= 0.5 {
        sqrt(0.5 * x)
    } else {
        1.0 - sqrt(0.5 * (1.0 - x))
    }
}
pub fn not(x: F) -> F {
    1.0 - x
}

// ---- T-norms ----

pub fn minimum(a: F, b: F) -> F {
    nmin(a, b)
}
pub fn algebraic_product(a: F, b: F) -> F {
    a * b
}
pub fn bounded_difference(a: F, b: F) -> F {
    nmax(0.0, a + b - 1.0)
}
pub fn drastic_product(a: F, b: F) -> F {
    if nmax(a, b) == 1.0 {
        nmin(a, b)
    } else {
        0.0
    }
}
pub fn einstein_product(a: F, b: F) -> F {
    (a * b) / (2.0 - (a + b - a * b))
}
pub fn hamacher_product(a: F, b: F) -> F {
    if a + b != 0.0 {
        (a * b) / (a + b - a * b)
    } else {
        0.0
    }
}
pub fn nilpotent_minimum(a: F, b: F) -> F {
    if a + b > 1.0 {
        nmin(a, b)
    } else {
        0.0
    }
}

// ---- S-norms ----

pub fn maximum(a: F, b: F) -> F {
    nmax(a, b)
}
pub fn algebraic_sum(a: F, b: F) -> F {
    a + b - (a * b)
}
pub fn bounded_sum(a: F, b: F) -> F {
    nmin(1.0, a + b)
}
pub fn drastic_sum(a: F, b: F) -> F {
    if nmin(a, b) == 0.0 {
        nmax(a, b)
    } else {
        1.0
    }
}
pub fn einstein_sum(a: F, b: F) -> F {
    (a + b) / (1.0 + a * b)
}
pub fn hamacher_sum(a: F, b: F) -> F {
    if a * b != 1.0 {
        (a + b - 2.0 * a * b) / (1.0 - a * b)
    } else {
        1.0
    }
}
pub fn nilpotent_maximum(a: F, b: F) -> F {
    if a + b < 1.0 {
        nmax(a, b)
    } else {
        1.0
    }
}
pub fn normalized_sum(a: F, b: F) -> F {
    (a + b) / nmax(1.0, a + b)
}
pub fn unbounded_sum(a: F, b: F) -> F {
    a + b
}

// ---- activations and defuzzification (fuzzylite's WeightedAverage / WeightedSum) ----

/// fuzzylite's `Activated.degree` setter, `np.nan_to_num(w, nan=0, neginf=0, posinf=1)`:
/// applied to every activation and to every aggregated degree, so that a NaN (a NaN input,
/// a degenerate term) activates nothing instead of poisoning the output.
#[inline(always)]
pub fn activation(w: F) -> F {
    if w.is_nan() || w == -INF {
        0.0
    } else if w == INF {
        1.0
    } else {
        w
    }
}

/// `weighted_sum / weights`: NaN when nothing was activated or all weights are zero.
pub fn weighted_average(weighted_sum: F, weights: F) -> F {
    weighted_sum / weights
}
/// fuzzylite's `(weighted_sum / weights) * weights`: NaN (not 0) when all weights are zero.
pub fn weighted_sum(weighted_sum: F, weights: F) -> F {
    (weighted_sum / weights) * weights
}
}
