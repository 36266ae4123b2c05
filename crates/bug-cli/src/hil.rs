//! `bugsim hil`: hardware in the loop (\[0041\], \[0116\]). A robot (or a
//! replayed log) sends scans and poses; bugsim answers each scan with the
//! command its algorithm decides — the same bug-core code as in simulation.
//! The line protocol is in docs/hil.md and [`protocol`]; the bounded server
//! loop in [`server`] (both in bug-cli's library, so the fuzz targets drive
//! them and their unit tests run once); `bugsim hil-replay` ([`replay`]) is
//! a client that plays a scan log into a server.

pub mod replay;
pub use bug_cli::hil::{protocol, server};

use alloc::sync::Arc;
use core::net::SocketAddr;
use core::time::Duration;
use std::net::{TcpListener, ToSocketAddrs};
use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use clap::Args;

use crate::common::{load_map, load_params, parse_algorithm};
use protocol::{Config, Session};
use server::{DEFAULT_IDLE_SECONDS, DEFAULT_MAX_CLIENTS, Limits};

/// The default `--listen` address: loopback only.
const DEFAULT_LISTEN: &str = "127.0.0.1:7447";
/// Longest `--idle-timeout`: one day.
const MAX_IDLE_SECONDS: u64 = 86_400;

/// Arguments of `bugsim hil`.
#[derive(Debug, Args)]
pub struct HilArgs {
    /// Listen for TCP clients on ADDR:PORT (default 127.0.0.1:7447, loopback
    /// only; any other address needs --allow-remote).
    #[arg(long, conflicts_with = "stdio")]
    pub listen: Option<String>,
    /// Allow a --listen address that is not loopback: clients from other
    /// hosts, and the protocol has no authentication.
    #[arg(long, conflicts_with = "stdio")]
    pub allow_remote: bool,
    /// Most TCP clients connected at once; one more gets an error line and
    /// is closed.
    #[arg(long, value_name = "N", default_value_t = DEFAULT_MAX_CLIENTS, conflicts_with = "stdio")]
    pub max_clients: usize,
    /// Close a TCP client that sends nothing (or reads no reply) for this
    /// many seconds, after telling it (1 to 86400).
    #[arg(long, value_name = "SECONDS", default_value_t = DEFAULT_IDLE_SECONDS, conflicts_with = "stdio")]
    pub idle_timeout: u64,
    /// Speak the protocol on stdin/stdout instead (one session, ends at EOF).
    #[arg(long)]
    pub stdio: bool,
    /// Algorithm name (e.g. polyline-bug, arc-bug).
    #[arg(long)]
    pub algo: String,
    /// Parameter preset applied before the file and the `--set`s: default
    /// or patent-literal (docs/cli.md).
    #[arg(long, value_name = "NAME")]
    pub preset: Option<String>,
    /// Parameter file (TOML, keys as in `--set`).
    #[arg(long)]
    pub params: Option<PathBuf>,
    /// Override one parameter, e.g. --set step=0.05 (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub sets: Vec<String>,
    /// A map to simulate in: a hello with "start" then also gets the
    /// simulated trajectory from there to the goal.
    #[arg(long)]
    pub map: Option<PathBuf>,
    /// Parameter units per client unit: e.g. 40 for a robot in metres with
    /// the patent's parameters (2.5 cm per unit). Lengths in are multiplied
    /// by it, lengths out divided.
    #[arg(long, default_value_t = 1.0)]
    pub scale: f64,
}

/// Runs `bugsim hil`.
pub fn execute(args: &HilArgs) -> Result<()> {
    if !(args.scale.is_finite() && args.scale > 0.0) {
        bail!("--scale {}: must be positive", args.scale);
    }
    if args.max_clients == 0 {
        bail!("--max-clients 0: must be at least 1");
    }
    if !(1..=MAX_IDLE_SECONDS).contains(&args.idle_timeout) {
        bail!(
            "--idle-timeout {}: must be between 1 and {MAX_IDLE_SECONDS} seconds",
            args.idle_timeout
        );
    }
    let limits = Limits {
        max_clients: args.max_clients,
        idle: Duration::from_secs(args.idle_timeout),
    };
    // Checked before the parameters and the map are loaded, so a refused
    // address costs nothing.
    let listen = args.listen.as_deref().unwrap_or(DEFAULT_LISTEN);
    let addrs = listen_addresses(listen, args)?;
    let config = Config {
        algorithm: parse_algorithm(&args.algo)?,
        params: load_params(args.preset.as_deref(), args.params.as_deref(), &args.sets)?,
        map: args.map.as_deref().map(load_map).transpose()?.map(Arc::new),
        scale: args.scale,
    };
    if args.stdio {
        let stdin = std::io::stdin();
        let stdout = std::io::stdout();
        server::serve(stdin.lock(), stdout.lock(), Session::new(config), limits.idle).context("stdio")?;
        return Ok(());
    }
    let listener = TcpListener::bind(&addrs[..]).with_context(|| format!("cannot listen on {listen}"))?;
    let local = listener.local_addr().context("listening socket")?;
    announce(local, &config, limits);
    server::accept(&listener, &config, limits);
    bail!("listener on {local} closed")
}

/// The addresses `--listen` names, each loopback unless `--allow-remote`.
fn listen_addresses(listen: &str, args: &HilArgs) -> Result<Vec<SocketAddr>> {
    if args.stdio {
        return Ok(Vec::new());
    }
    let addrs: Vec<SocketAddr> = listen
        .to_socket_addrs()
        .with_context(|| format!("--listen {listen}: not an ADDR:PORT (e.g. 127.0.0.1:7447)"))?
        .collect();
    if addrs.is_empty() {
        bail!("--listen {listen}: names no address");
    }
    if let Some(remote) = addrs.iter().find(|a| !a.ip().is_loopback())
        && !args.allow_remote
    {
        bail!(
            "--listen {listen}: {} is not a loopback address; add --allow-remote to accept clients from \
             other hosts (the protocol has no authentication)",
            remote.ip()
        );
    }
    Ok(addrs)
}

fn announce(local: SocketAddr, config: &Config, limits: Limits) {
    let reach = if local.ip().is_loopback() {
        "loopback only: clients on this machine; --listen ADDR:PORT --allow-remote to accept others"
    } else {
        "reachable from other hosts"
    };
    eprintln!(
        "bugsim hil: listening on {local} ({reach}); protocol v{}, one JSON object per line, algorithm {}; \
         at most {} clients, idle timeout {} s",
        protocol::VERSION,
        config.algorithm.name(),
        limits.max_clients,
        limits.idle.as_secs()
    );
    if !local.ip().is_loopback() {
        eprintln!(
            "bugsim hil: warning: {local} accepts clients from other hosts, and the protocol has no authentication"
        );
    }
}
