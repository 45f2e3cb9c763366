//! fuzzy_core: Takagi-Sugeno inference in fixed-size arrays (in progress).
#![no_std]
