//! Case 2 with the f32 tick: 3 obstacles (the scene), then 4 (cost).
#![no_std]
#![no_main]

use arm_firmware::{case2, runtime, tick32::Tick32};

#[cortex_m_rt::entry]
fn main() -> ! {
    runtime::main("case2_f32", |out| {
        for obstacles in [&case2::obstacles()?[..], &case2::obstacles4()?[..]] {
            let arm = case2::arm();
            let tick = Tick32::new(&arm, &case2::GAINS, obstacles, case2::goal(), arm)?;
            runtime::case(out, "f32", obstacles, tick);
        }
        Ok(())
    })
}
