//! `bugsim hil`: hardware in the loop (\[0041\], \[0116\]). A robot (or a
//! replayed log) sends scans and poses; bugsim answers each scan with the
//! command its algorithm decides — the same bug-core code as in simulation.
//! The line protocol is in docs/hil.md and [`protocol`]; `bugsim hil-replay`
//! ([`replay`]) is a client that plays a scan log into a server.

pub mod protocol;
pub mod replay;

use alloc::sync::Arc;
use core::net::SocketAddr;
use std::io::{BufRead, BufReader, Write};
use std::net::{TcpListener, TcpStream};
use std::path::PathBuf;

use anyhow::{Context, Result, anyhow, bail};
use clap::Args;

use crate::common::{load_map, load_params, parse_algorithm};
use protocol::{Config, Reply, Session, encode};

/// Longest accepted line, in bytes (1 MiB); a longer one gets an error.
pub const MAX_LINE: usize = 1 << 20;

/// Arguments of `bugsim hil`.
#[derive(Debug, Args)]
pub struct HilArgs {
    /// Listen for TCP clients on ADDR:PORT (default 127.0.0.1:7447, loopback only).
    #[arg(long, conflicts_with = "stdio")]
    pub listen: Option<String>,
    /// Speak the protocol on stdin/stdout instead (one session, ends at EOF).
    #[arg(long)]
    pub stdio: bool,
    /// Algorithm name (e.g. polyline-bug, arc-bug).
    #[arg(long)]
    pub algo: String,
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
    let config = Config {
        algorithm: parse_algorithm(&args.algo)?,
        params: load_params(args.params.as_deref(), &args.sets)?,
        map: args.map.as_deref().map(load_map).transpose()?.map(Arc::new),
        scale: args.scale,
    };
    if args.stdio {
        let stdin = std::io::stdin();
        let stdout = std::io::stdout();
        serve(stdin.lock(), stdout.lock(), Session::new(config)).context("stdio")?;
        return Ok(());
    }
    let addr = args.listen.as_deref().unwrap_or("127.0.0.1:7447");
    let listener = TcpListener::bind(addr).with_context(|| format!("cannot listen on {addr}"))?;
    let local = listener.local_addr().context("listening socket")?;
    announce(local, &config);
    for conn in listener.incoming() {
        match conn {
            Ok(stream) => {
                let config = config.clone();
                std::thread::spawn(move || connection(stream, config));
            }
            Err(e) => eprintln!("bugsim hil: accept failed: {e}"),
        }
    }
    bail!("listener on {local} closed")
}

fn announce(local: SocketAddr, config: &Config) {
    let reach = if local.ip().is_loopback() {
        "loopback only: clients on this machine; --listen 0.0.0.0:PORT to accept others"
    } else {
        "reachable from other hosts; the protocol has no authentication"
    };
    eprintln!(
        "bugsim hil: listening on {local} ({reach}); protocol v{}, one JSON object per line, algorithm {}",
        protocol::VERSION,
        config.algorithm.name()
    );
}

fn connection(stream: TcpStream, config: Config) {
    let peer = stream
        .peer_addr()
        .map_or_else(|_| "unknown peer".to_string(), |p| p.to_string());
    eprintln!("bugsim hil: {peer} connected");
    // One short line each way per cycle: send at once, no Nagle delay.
    if let Err(e) = stream.set_nodelay(true) {
        eprintln!("bugsim hil: {peer}: cannot disable Nagle's algorithm: {e}");
    }
    let result = stream
        .try_clone()
        .map_err(|e| anyhow!(e))
        .and_then(|w| serve(BufReader::new(stream), w, Session::new(config)));
    match result {
        Ok(lines) => eprintln!("bugsim hil: {peer} disconnected after {lines} lines"),
        Err(e) => eprintln!("bugsim hil: {peer} dropped: {e:#}"),
    }
}

/// Answers each line of `input` on `output` until end of input; returns the
/// number of lines read.
pub fn serve(mut input: impl BufRead, mut output: impl Write, mut session: Session) -> Result<u64> {
    let mut buf = Vec::new();
    let mut lines = 0u64;
    loop {
        buf.clear();
        let (got, too_long) = read_line_limited(&mut input, &mut buf, MAX_LINE)?;
        if got == 0 {
            return Ok(lines);
        }
        lines += 1;
        let replies = if too_long {
            // Keep the session's line count in step with the client's.
            session.handle("");
            vec![Reply::Error {
                message: format!("line {lines}: longer than {MAX_LINE} bytes; skipped"),
            }]
        } else {
            match core::str::from_utf8(&buf) {
                Ok(text) => session.handle(text),
                Err(e) => {
                    session.handle("");
                    vec![Reply::Error {
                        message: format!("line {lines}: not UTF-8 ({e})"),
                    }]
                }
            }
        };
        for r in &replies {
            writeln!(output, "{}", encode(r))?;
        }
        output.flush()?;
    }
}

/// Reads one line (without its newline) into `buf`, keeping at most `limit`
/// bytes; returns the bytes consumed (0 at end of input) and whether the
/// line was longer than `limit`.
fn read_line_limited(input: &mut impl BufRead, buf: &mut Vec<u8>, limit: usize) -> std::io::Result<(usize, bool)> {
    let (mut consumed, mut too_long) = (0usize, false);
    loop {
        let chunk = match input.fill_buf() {
            Ok(c) => c,
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
            Err(e) => return Err(e),
        };
        if chunk.is_empty() {
            return Ok((consumed, too_long));
        }
        let (take, done) = match chunk.iter().position(|&b| b == b'\n') {
            Some(i) => (i + 1, true),
            None => (chunk.len(), false),
        };
        let body = &chunk[..if done { take - 1 } else { take }];
        if buf.len() + body.len() > limit {
            too_long = true;
        } else {
            buf.extend_from_slice(body);
        }
        input.consume(take);
        consumed += take;
        if done {
            return Ok((consumed, too_long));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn long_lines_are_cut_and_reported_and_the_next_line_still_works() {
        let mut input = Vec::new();
        input.extend(core::iter::repeat_n(b'x', 50));
        input.extend_from_slice(b"\r\nshort\nlast");
        let mut r = std::io::Cursor::new(input);
        let mut buf = Vec::new();
        assert_eq!(read_line_limited(&mut r, &mut buf, 10).expect("read"), (52, true));
        buf.clear();
        assert_eq!(read_line_limited(&mut r, &mut buf, 10).expect("read"), (6, false));
        assert_eq!(buf, b"short");
        buf.clear();
        assert_eq!(read_line_limited(&mut r, &mut buf, 10).expect("read"), (4, false));
        assert_eq!(buf, b"last");
        buf.clear();
        assert_eq!(read_line_limited(&mut r, &mut buf, 10).expect("read"), (0, false));
    }
}
