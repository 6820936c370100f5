//! The `v2x-emu` command line.
//!
//! One module per subcommand; [`args`] holds what several of them share.

mod args;
mod bench;
mod channel;
mod config;
mod echo;
mod layout;
mod nodes;
mod run;
mod sweep;

use anyhow::{bail, Result};
use args::TransportArg;
use bench::BenchTransport;
use clap::{Parser, Subcommand};
use std::io::IsTerminal;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

#[derive(Parser)]
#[command(
    name = "v2x-emu",
    version,
    about = "V2X network emulator: adaptive CSMA/CA beacon MAC with games, over a shared 5.9 GHz channel"
)]
struct Cli {
    #[command(subcommand)]
    cmd: Cmd,
}

#[derive(Subcommand)]
enum Cmd {
    /// Run one emulation and write summary.json and CSVs (all in one process).
    Run(run::RunArgs),
    /// Run the channel alone: it publishes the scenario, waits for the node processes
    /// (`v2x-emu nodes`), runs, and writes summary.json and CSVs.
    Channel(channel::ChannelArgs),
    /// Host a group of vehicles and RSUs in one process, for the channel's run.
    Nodes(nodes::NodesArgs),
    /// Measure the real-time factor (simulated s per wall s) on the standard cases.
    Bench(bench::BenchArgs),
    /// Print a complete scenario file (every key, with its value) or check one.
    Config(config::ConfigArgs),
    /// Run a grid of radius × vehicles × variant × seed (direct transport, in parallel,
    /// resumable) and write tidy CSVs and plots.
    Sweep(sweep::SweepArgs),
    /// Draw the scenario: circle, streets, RSUs and vehicles at t = 0.
    Layout(layout::LayoutArgs),
    /// Print a user-facing topic as JSON lines (/clock, /v2x/<node>/rx,
    /// /v2x/<node>/state, /v2x/channel/stats), as `ros2 topic echo` would.
    Echo(echo::EchoArgs),
}

/// Whether a log line of a library whose lines a peer can provoke at will (the live
/// view's server: one per message a viewer sends on an unknown channel) is shown: the
/// first five of each line, then every thousandth.
fn rate_limited(meta: &tracing::Metadata<'_>) -> bool {
    static SEEN: std::sync::Mutex<Option<std::collections::HashMap<tracing::callsite::Identifier, u64>>> =
        std::sync::Mutex::new(None);
    if !meta.is_event() || !meta.target().starts_with("foxglove") {
        return true;
    }
    let Ok(mut seen) = SEEN.lock() else { return true };
    let n = seen.get_or_insert_with(Default::default).entry(meta.callsite()).or_insert(0);
    *n += 1;
    v2x_ros2::wire::noisy(*n)
}

pub(crate) fn main() {
    // Until a run's estimate says otherwise, no single allocation over 1 GiB: nothing
    // before a run needs one, and a forged DDS sample must not get one.
    crate::sys::set_bounds(1 << 30, u64::MAX);
    let filter = tracing_subscriber::EnvFilter::try_from_default_env()
        // RustDDS logs harmless errors when it leaves multicast groups of interfaces that
        // are already gone (containers, namespaces at teardown): udp_listener is off. Its
        // message receiver logs one line per bad packet, at whatever rate a foreign peer
        // sends them (unprotected messages in a secured domain, undecodable
        // submessages): off too; v2x-emu counts and logs what reaches its protocol,
        // rate-limited. RUST_LOG brings them back.
        .unwrap_or_else(|_| {
            tracing_subscriber::EnvFilter::new(
                "warn,rustdds=error,rustdds::network::udp_listener=off,rustdds::rtps::message_receiver=off,ros2_client=error",
            )
        });
    {
        use tracing_subscriber::layer::SubscriberExt as _;
        use tracing_subscriber::util::SubscriberInitExt as _;
        use tracing_subscriber::Layer as _;
        let fmt =
            tracing_subscriber::fmt::layer().with_writer(std::io::stderr).with_ansi(std::io::stderr().is_terminal());
        tracing_subscriber::registry()
            .with(
                fmt.with_filter(filter)
                    .with_filter(tracing_subscriber::filter::dynamic_filter_fn(|m, _| rate_limited(m))),
            )
            .init();
    }
    let cli = Cli::parse();
    // DDS Security, SROS2-style, for every command that speaks DDS.
    let enclave = match &cli.cmd {
        Cmd::Run(a) if a.transport == TransportArg::Ros2 => Some(a.ros2.enclave.as_deref()),
        Cmd::Channel(a) => Some(a.ros2.enclave.as_deref()),
        Cmd::Nodes(a) => Some(a.enclave.as_deref()),
        Cmd::Echo(a) => Some(a.enclave.as_deref()),
        Cmd::Bench(a) if a.transport != BenchTransport::Direct => Some(None),
        _ => None,
    };
    if let Some(enclave) = enclave {
        match v2x_ros2::dds::security_from_env(enclave) {
            Ok(sec) => {
                if let Some(s) = &sec {
                    eprintln!("DDS Security on: enclave {} of keystore {}", s.enclave, s.keystore.display());
                }
                v2x_ros2::dds::set_security(sec);
            }
            Err(e) => {
                eprintln!("error: {e}");
                std::process::exit(2);
            }
        }
    }
    let r = match cli.cmd {
        Cmd::Run(a) => run::cmd_run(a),
        Cmd::Channel(a) => channel::cmd_channel(a),
        Cmd::Nodes(a) => nodes::cmd_nodes(a),
        Cmd::Bench(a) => bench::cmd_bench(a),
        Cmd::Config(a) => config::cmd_config(a),
        Cmd::Sweep(a) => sweep::cmd_sweep(a),
        Cmd::Layout(a) => layout::cmd_layout(a),
        Cmd::Echo(a) => echo::cmd_echo(a),
    };
    if let Err(e) = r {
        eprintln!("error: {e:#}");
        std::process::exit(2);
    }
}

/// Exit code of a run aborted by a second signal (a first one ends it cleanly: 130).
pub(crate) const EXIT_ABORTED: i32 = 131;

/// Held by whoever ends the process: the signal handler aborting (131) or the run
/// exiting after its outputs are in place. Without it a second signal that comes as the
/// run exits could mark the folder aborted while the process exits 130.
static EXITING: std::sync::Mutex<()> = std::sync::Mutex::new(());

/// Exit with `code` once the outputs are in place, unless an abort is under way (then
/// it finishes, and exits 131).
pub(crate) fn exit_after_outputs(code: i32) -> ! {
    let _held = EXITING.lock();
    std::process::exit(code)
}

/// SIGINT, SIGTERM and SIGHUP end a run cleanly (outputs so far, marked partial); a
/// second signal aborts at once with [`EXIT_ABORTED`], its output folders marked
/// `INCOMPLETE` (a recording left as `v2x_0.mcap.part`, never under its final name).
pub(crate) fn stop_on_signals(what: &'static str) -> Arc<AtomicBool> {
    let stop = Arc::new(AtomicBool::new(false));
    let s = stop.clone();
    let _ = ctrlc::set_handler(move || {
        if s.swap(true, Ordering::SeqCst) {
            let _held = EXITING.lock();
            let withdrawn = v2x_record::bag::withdraw_finished();
            let dirs = v2x_emu::lab::output::mark_aborted("aborted by a second signal");
            let marked: Vec<String> = dirs.iter().map(|d| d.join("INCOMPLETE").display().to_string()).collect();
            eprintln!(
                "\naborted by a second signal: outputs not written{}",
                if marked.is_empty() { String::new() } else { format!(" ({} says so)", marked.join(", ")) }
            );
            for d in withdrawn {
                eprintln!(
                    "the recording in {} is left as {}: the run did not finish",
                    d.display(),
                    v2x_record::bag::PART_FILE
                );
            }
            std::process::exit(EXIT_ABORTED);
        }
        eprintln!("\ninterrupted: {what} (signal again to abort)");
    });
    stop
}

pub(crate) fn secs(flag: &str, v: f64, max: f64) -> Result<std::time::Duration> {
    if !(v.is_finite() && v > 0.0 && v <= max) {
        bail!("{flag} {v}: allowed range is (0, {max}] s");
    }
    Ok(std::time::Duration::from_secs_f64(v))
}

pub(crate) fn progress_bar(quiet: bool, duration_s: f64) -> Option<indicatif::ProgressBar> {
    (!quiet && std::io::stderr().is_terminal()).then(|| {
        let b = indicatif::ProgressBar::new((duration_s * 1000.0) as u64);
        b.set_style(
            indicatif::ProgressStyle::with_template(
                "{bar:40} {pos}/{len} ms simulated  [{elapsed_precise}, eta {eta}]",
            )
            .expect("valid template"),
        );
        b
    })
}
