//! `pil-twin [--steps N] [--guidance track|paper] [--icount] [--footprint] [ELF]`: runs the twin
//! check (firmware in QEMU against the in-process node, closed loop through the MMG plant, with
//! the guidance law given, track control by default) and prints what it covered.
//! With `--footprint` the ELF must be the `footprint` build: at the end of the run the firmware
//! is told to report, and its `footprint:` line is printed. Exit status 0 = identical.

use std::process::ExitCode;
use std::time::Duration;

use autopilot_core::autopilot::GuidanceLaw;
use fw_host_harness::firmware;
use fw_host_harness::twin::{self, TwinScenario};
use qemu_process::{Qemu, QemuConfig};

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("pil-twin: {e}");
            ExitCode::FAILURE
        }
    }
}

fn run() -> Result<(), Box<dyn std::error::Error>> {
    let mut steps = 1500usize;
    let mut icount = false;
    let mut guidance = GuidanceLaw::default();
    let mut footprint = false;
    let mut elf = None;
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        match arg.as_str() {
            "--steps" => {
                let v = args.next().ok_or("--steps needs a number")?;
                steps = v
                    .parse()
                    .map_err(|_| format!("--steps: `{v}` is not a number"))?;
            }
            "--guidance" => {
                guidance = match args.next().as_deref() {
                    Some("track") => GuidanceLaw::Track,
                    Some("paper") => GuidanceLaw::Paper,
                    other => {
                        return Err(format!("--guidance: `{other:?}` is not track or paper").into());
                    }
                };
            }
            "--icount" => icount = true,
            "--footprint" => footprint = true,
            a if a.starts_with('-') => return Err(format!("unknown option `{a}`").into()),
            a => elf = Some(a.to_string()),
        }
    }
    let elf = elf.map_or_else(|| firmware::elf("autopilot"), Into::into);
    let mut config = QemuConfig::mps2_an386(&elf);
    if icount {
        config.icount_shift = Some(0);
    }
    let mut qemu = Qemu::spawn(&config)?;
    let scenario = TwinScenario {
        guidance,
        ..TwinScenario::berthing(steps)
    };
    let report = twin::run(&mut qemu, &scenario)?;
    println!(
        "pil-twin: identical: {} frames ({} measurement steps, {} with a rejected NaN input, {} reply bytes) in {:.2} s; modes (first step) {:?}; firmware {}",
        report.frames,
        report.steps,
        report.rejected_inputs,
        report.reply_bytes,
        report.elapsed.as_secs_f64(),
        report.modes,
        elf.display()
    );
    if footprint {
        let (status, output) = qemu.finish(Duration::from_secs(10))?;
        let line = output.lines().find(|l| l.starts_with("footprint:")).ok_or_else(|| {
            format!("the firmware printed no footprint line (not the footprint build?); exit {status}, output:\n{output}")
        })?;
        if !status.success() {
            return Err(format!("the footprint firmware failed ({status}):\n{output}").into());
        }
        println!("{line}");
    }
    Ok(())
}
