//! Case 2 with the f64 tick (arm_dyn's own): 3 obstacles (the scene), then 4 (cost).
#![no_std]
#![no_main]

use arm_firmware::{case2, runtime, tick64::Tick64};

#[cortex_m_rt::entry]
fn main() -> ! {
    runtime::main("case2_f64", |out| {
        for obstacles in [&case2::obstacles()?[..], &case2::obstacles4()?[..]] {
            let tick = Tick64::new(case2::controller()?, case2::arm(), obstacles, case2::goal());
            runtime::case(out, "f64", obstacles, tick);
        }
        Ok(())
    })
}
