//! The bounded, polite server half of `bugsim hil`: [`serve`] answers one
//! client's lines with a [`Session`]; [`accept`] admits TCP clients up to
//! [`Limits::max_clients`] and gives each its own thread and session.
//!
//! What a hostile or broken client can cost is bounded: a line keeps at most
//! [`MAX_LINE`] bytes in memory (a longer one is answered with an `error` the
//! moment it passes the cap, and skipped up to its newline); a scan carries
//! at most [`protocol::MAX_RANGES`](super::protocol::MAX_RANGES) ranges; a
//! client that sends nothing, or reads nothing, for [`Limits::idle`] is told
//! and closed; a client beyond the cap gets one refusal line and is closed.

use alloc::sync::Arc;
use core::sync::atomic::{AtomicUsize, Ordering};
use core::time::Duration;
use std::io::{self, BufRead, BufReader, ErrorKind, Write};
use std::net::{TcpListener, TcpStream};

use super::protocol::{Config, Reply, Session, encode};

/// Longest accepted line, in bytes (1 MiB); a longer one gets an error.
pub const MAX_LINE: usize = 1 << 20;
/// Line buffer a session keeps between lines; a longer line's is freed.
const KEEP_BUFFER: usize = 64 << 10;
/// Default of `--max-clients`: room for a fleet of robots and their tools.
pub const DEFAULT_MAX_CLIENTS: usize = 32;
/// Default of `--idle-timeout`, in seconds: a robot parked for minutes
/// keeps its session, a client that went away frees its slot.
pub const DEFAULT_IDLE_SECONDS: u64 = 300;

/// What the TCP server allows each client and all of them together.
#[derive(Debug, Clone, Copy)]
pub struct Limits {
    /// Most clients connected at once; one more is refused.
    pub max_clients: usize,
    /// A client that sends nothing (or accepts no reply) this long is closed.
    pub idle: Duration,
}

/// How a session ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Ending {
    /// The client closed its side (end of input).
    Closed,
    /// Nothing arrived for the idle timeout; the client was told.
    Idle,
}

/// Answers each line of `input` on `output` until end of input, or until a
/// read times out (a socket's read timeout is the idle timeout, `idle` names
/// it in the goodbye). Returns the number of lines read and how it ended.
pub fn serve(
    input: impl BufRead,
    mut output: impl Write,
    mut session: Session,
    idle: Duration,
) -> io::Result<(u64, Ending)> {
    let mut reader = LineReader::new(input, MAX_LINE);
    let mut lines = 0u64;
    loop {
        let line = match reader.next_line() {
            Ok(line) => line,
            Err(e) if matches!(e.kind(), ErrorKind::WouldBlock | ErrorKind::TimedOut) => {
                let message = format!(
                    "nothing received for {} s (--idle-timeout); closing the connection",
                    idle.as_secs()
                );
                writeln!(output, "{}", encode(&Reply::Error { message }))?;
                output.flush()?;
                return Ok((lines, Ending::Idle));
            }
            Err(e) => return Err(e),
        };
        let replies = match line {
            Line::End => return Ok((lines, Ending::Closed)),
            Line::TooLong => {
                lines += 1;
                // Keep the session's line count in step with the client's.
                session.handle("");
                vec![Reply::Error {
                    message: format!("line {lines}: longer than {MAX_LINE} bytes; skipped up to its newline"),
                }]
            }
            Line::Text(bytes) => {
                lines += 1;
                match core::str::from_utf8(bytes) {
                    Ok(text) => session.handle(text),
                    Err(e) => {
                        session.handle("");
                        vec![Reply::Error {
                            message: format!("line {lines}: not UTF-8 ({e})"),
                        }]
                    }
                }
            }
        };
        for r in &replies {
            writeln!(output, "{}", encode(r))?;
        }
        output.flush()?;
    }
}

/// Accepts clients on `listener` forever: each admitted one gets its own
/// thread and session; one beyond `limits.max_clients` gets a refusal line
/// and is closed. Progress goes to stderr, one line per event.
pub fn accept(listener: &TcpListener, config: &Config, limits: Limits) {
    let connected = Arc::new(AtomicUsize::new(0));
    for conn in listener.incoming() {
        let stream = match conn {
            Ok(stream) => stream,
            Err(e) => {
                eprintln!("bugsim hil: accept failed: {e}");
                // Out of descriptors, say: give closing clients a moment
                // instead of spinning on the same error.
                std::thread::sleep(Duration::from_millis(50));
                continue;
            }
        };
        let Some(slot) = Slot::take(&connected, limits.max_clients) else {
            refuse(stream, limits.max_clients);
            continue;
        };
        let config = config.clone();
        let spawned = std::thread::Builder::new()
            .name("hil client".into())
            .spawn(move || connection(stream, config, limits.idle, slot));
        if let Err(e) = spawned {
            eprintln!("bugsim hil: cannot start a client thread: {e}");
        }
    }
}

/// One admitted client's place among `max_clients`, given back on drop.
#[derive(Debug)]
struct Slot(Arc<AtomicUsize>);

impl Slot {
    fn take(connected: &Arc<AtomicUsize>, max: usize) -> Option<Self> {
        connected
            .fetch_update(Ordering::AcqRel, Ordering::Acquire, |n| (n < max).then_some(n + 1))
            .ok()
            .map(|_| Self(Arc::clone(connected)))
    }
}

impl Drop for Slot {
    fn drop(&mut self) {
        self.0.fetch_sub(1, Ordering::AcqRel);
    }
}

fn peer_name(stream: &TcpStream) -> String {
    stream
        .peer_addr()
        .map_or_else(|_| "unknown peer".to_string(), |p| p.to_string())
}

fn refuse(mut stream: TcpStream, max: usize) {
    let peer = peer_name(&stream);
    let message = format!("server full: {max} clients connected (--max-clients {max}); try again later");
    eprintln!("bugsim hil: {peer} refused: {max} clients connected");
    // A fresh socket's send buffer takes one short line; the timeout only
    // guards the accept loop against a peer that is already gone.
    let _ = stream.set_write_timeout(Some(Duration::from_secs(1)));
    let _ = writeln!(stream, "{}", encode(&Reply::Error { message }));
    let _ = stream.shutdown(std::net::Shutdown::Both);
}

fn connection(stream: TcpStream, config: Config, idle: Duration, _slot: Slot) {
    let peer = peer_name(&stream);
    eprintln!("bugsim hil: {peer} connected");
    // One short line each way per cycle: send at once, no Nagle delay.
    if let Err(e) = stream.set_nodelay(true) {
        eprintln!("bugsim hil: {peer}: cannot disable Nagle's algorithm: {e}");
    }
    let result = stream
        .set_read_timeout(Some(idle))
        .and_then(|()| stream.set_write_timeout(Some(idle)))
        .and_then(|()| stream.try_clone())
        .and_then(|w| serve(BufReader::new(stream), w, Session::new(config), idle));
    match result {
        Ok((lines, Ending::Closed)) => eprintln!("bugsim hil: {peer} disconnected after {lines} lines"),
        Ok((lines, Ending::Idle)) => eprintln!("bugsim hil: {peer} idle, closed after {lines} lines"),
        Err(e) => eprintln!("bugsim hil: {peer} dropped: {e}"),
    }
}

/// One line as [`LineReader::next_line`] found it.
#[derive(Debug, PartialEq, Eq)]
enum Line<'a> {
    /// A line within the cap, without its newline.
    Text(&'a [u8]),
    /// A line past the cap, reported as soon as it passed it; its rest is
    /// skipped by the next call.
    TooLong,
    /// End of input.
    End,
}

/// Splits input into lines, never holding more than `limit` bytes of one.
#[derive(Debug)]
struct LineReader<R> {
    input: R,
    buf: Vec<u8>,
    limit: usize,
    /// Inside a line already reported as too long: drop bytes up to its
    /// newline.
    skipping: bool,
}

impl<R: BufRead> LineReader<R> {
    fn new(input: R, limit: usize) -> Self {
        Self {
            input,
            buf: Vec::new(),
            limit,
            skipping: false,
        }
    }

    fn next_line(&mut self) -> io::Result<Line<'_>> {
        self.buf.clear();
        // A session that once sent a long line does not keep its buffer.
        self.buf.shrink_to(KEEP_BUFFER);
        let mut started = false;
        loop {
            let chunk = match self.input.fill_buf() {
                Ok(c) => c,
                Err(e) if e.kind() == ErrorKind::Interrupted => continue,
                Err(e) => return Err(e),
            };
            if chunk.is_empty() {
                // A last line without a newline still counts.
                return Ok(if started { Line::Text(&self.buf) } else { Line::End });
            }
            let newline = chunk.iter().position(|&b| b == b'\n');
            let (body, take) = newline.map_or((chunk.len(), chunk.len()), |i| (i, i + 1));
            if self.skipping {
                self.skipping = newline.is_none();
                self.input.consume(take);
                continue;
            }
            started = true;
            if self.buf.len() + body > self.limit {
                self.skipping = newline.is_none();
                self.input.consume(take);
                return Ok(Line::TooLong);
            }
            self.buf.extend_from_slice(&chunk[..body]);
            self.input.consume(take);
            if newline.is_some() {
                return Ok(Line::Text(&self.buf));
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn long_lines_are_reported_at_the_cap_and_skipped_and_the_next_line_still_works() {
        let mut input = Vec::new();
        input.extend(core::iter::repeat_n(b'x', 50));
        input.extend_from_slice(b"\r\nshort\n\nlast");
        // A tiny buffer, so the long line arrives in many chunks.
        let mut r = LineReader::new(BufReader::with_capacity(4, io::Cursor::new(input)), 10);
        assert_eq!(r.next_line().expect("read"), Line::TooLong);
        assert_eq!(r.next_line().expect("read"), Line::Text(b"short"));
        assert_eq!(r.next_line().expect("read"), Line::Text(b""));
        assert_eq!(r.next_line().expect("read"), Line::Text(b"last"));
        assert_eq!(r.next_line().expect("read"), Line::End);
        assert!(r.buf.capacity() <= 16, "kept {} bytes", r.buf.capacity());
    }

    #[test]
    fn a_long_line_without_a_newline_is_reported_before_its_end() {
        // A reader that would block after the cap: the error must not wait
        // for the rest of the line.
        struct Endless(usize);
        impl io::Read for Endless {
            fn read(&mut self, out: &mut [u8]) -> io::Result<usize> {
                if self.0 == 0 {
                    return Err(io::Error::new(ErrorKind::WouldBlock, "no more yet"));
                }
                let n = out.len().min(self.0);
                out[..n].fill(b'y');
                self.0 -= n;
                Ok(n)
            }
        }
        let mut r = LineReader::new(BufReader::with_capacity(8, Endless(40)), 16);
        assert_eq!(r.next_line().expect("read"), Line::TooLong);
        let e = r.next_line().expect_err("blocks");
        assert_eq!(e.kind(), ErrorKind::WouldBlock);
    }
}
