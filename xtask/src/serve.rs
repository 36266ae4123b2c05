//! `cargo xtask serve [--port 8080] [--release]`: builds the site and serves
//! it on 127.0.0.1 only.
//!
//! A small static file server on `std::net`: GET and HEAD, one thread per
//! connection, `Connection: close`, the MIME types the site needs
//! (`application/wasm` for the module, so the browser can compile it while it
//! streams), no caching so a rebuild shows on reload. Loopback is a secure
//! origin, so browsers allow WebGPU there. [`bind`] and [`spawn`] are also
//! what `cargo xtask e2e` uses in-process.

use core::net::{Ipv4Addr, SocketAddr};
use std::fs;
use std::io::{BufRead, BufReader, Write};
use std::net::{TcpListener, TcpStream};
use std::path::{Component, Path, PathBuf};
use std::thread;

use anyhow::{Context, Result};
use clap::Parser;

use crate::web::{self, WebArgs};

/// Options of `cargo xtask serve`.
#[derive(Debug, Parser)]
#[command(name = "cargo xtask serve", about = "Build the web site and serve it on 127.0.0.1")]
pub struct ServeArgs {
    /// TCP port on 127.0.0.1 (0 picks a free one).
    #[arg(long, default_value_t = 8080)]
    pub port: u16,
    /// Optimised build (workspace profile `wasm-release`).
    #[arg(long)]
    pub release: bool,
}

/// Runs `cargo xtask serve` until interrupted.
pub fn run(args: &[String]) -> Result<()> {
    let opts = ServeArgs::parse_from(args);
    let site = web::build(&WebArgs {
        release: opts.release,
        profile: None,
        out: None,
        wasm_opt: false,
    })?;
    println!("{}", web::describe(&site));
    let listener = bind(opts.port)?;
    let addr = listener.local_addr()?;
    println!("serve: http://{addr}/  (Ctrl-C stops)");
    serve(&listener, &site.dir);
    Ok(())
}

/// Binds a listener on 127.0.0.1:`port`.
pub fn bind(port: u16) -> Result<TcpListener> {
    let addr = SocketAddr::from((Ipv4Addr::LOCALHOST, port));
    TcpListener::bind(addr).with_context(|| format!("binding {addr} (is the port in use? try --port)"))
}

/// Serves `root` on `listener` from a background thread.
pub fn spawn(listener: TcpListener, root: PathBuf) -> thread::JoinHandle<()> {
    thread::spawn(move || serve(&listener, &root))
}

/// Accepts connections forever, one thread each.
pub fn serve(listener: &TcpListener, root: &Path) {
    for stream in listener.incoming().flatten() {
        let root = root.to_path_buf();
        thread::spawn(move || {
            // A client that hangs up mid-response is no error of the server's.
            let _ = respond(stream, &root);
        });
    }
}

/// Reads one request and writes the response.
fn respond(stream: TcpStream, root: &Path) -> std::io::Result<()> {
    let mut reader = BufReader::new(stream.try_clone()?);
    let mut request_line = String::new();
    reader.read_line(&mut request_line)?;
    // Skip the headers: nothing in them changes the answer.
    let mut header = String::new();
    while reader.read_line(&mut header)? > 2 {
        header.clear();
    }
    let mut parts = request_line.split_whitespace();
    let (method, target) = (parts.next().unwrap_or(""), parts.next().unwrap_or(""));
    let mut out = stream;
    if method != "GET" && method != "HEAD" {
        return write_response(
            &mut out,
            "405 Method Not Allowed",
            "text/plain",
            b"GET or HEAD only\n",
            false,
        );
    }
    let head_only = method == "HEAD";
    match resolve(root, target).and_then(|p| fs::read(&p).ok().map(|body| (p, body))) {
        Some((path, body)) => write_response(&mut out, "200 OK", mime_type(&path), &body, head_only),
        None => write_response(&mut out, "404 Not Found", "text/plain", b"not found\n", head_only),
    }
}

fn write_response(out: &mut TcpStream, status: &str, mime: &str, body: &[u8], head_only: bool) -> std::io::Result<()> {
    let header = format!(
        "HTTP/1.1 {status}\r\nContent-Type: {mime}\r\nContent-Length: {}\r\nCache-Control: no-store\r\n\
         X-Content-Type-Options: nosniff\r\nConnection: close\r\n\r\n",
        body.len()
    );
    out.write_all(header.as_bytes())?;
    if !head_only {
        out.write_all(body)?;
    }
    out.flush()
}

/// Maps a request target to a file under `root`, or `None` if it would
/// leave `root` or names nothing. `/` and directories give their index.html.
fn resolve(root: &Path, target: &str) -> Option<PathBuf> {
    let path = target.split(['?', '#']).next().unwrap_or("");
    let decoded = percent_decode(path)?;
    let mut file = root.to_path_buf();
    for component in Path::new(decoded.trim_start_matches('/')).components() {
        match component {
            Component::Normal(part) => file.push(part),
            Component::CurDir => {}
            _ => return None,
        }
    }
    if file.is_dir() {
        file.push("index.html");
    }
    file.is_file().then_some(file)
}

/// Decodes `%XX` escapes; `None` on a malformed escape or non-UTF-8 result.
fn percent_decode(s: &str) -> Option<String> {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = core::str::from_utf8(bytes.get(i + 1..i + 3)?).ok()?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}

/// The Content-Type for a file, by extension.
fn mime_type(path: &Path) -> &'static str {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .unwrap_or("")
        .to_ascii_lowercase();
    match ext.as_str() {
        "html" | "htm" => "text/html; charset=utf-8",
        "js" | "mjs" => "text/javascript; charset=utf-8",
        "wasm" => "application/wasm",
        "css" => "text/css; charset=utf-8",
        "json" => "application/json",
        "md" => "text/markdown; charset=utf-8",
        "txt" => "text/plain; charset=utf-8",
        "svg" => "image/svg+xml",
        "png" => "image/png",
        "jpg" | "jpeg" => "image/jpeg",
        "gif" => "image/gif",
        "bmp" => "image/bmp",
        "ico" => "image/x-icon",
        _ => "application/octet-stream",
    }
}

#[cfg(test)]
mod tests {
    use std::io::Read;

    use super::*;

    fn get(addr: SocketAddr, target: &str) -> String {
        let mut s = TcpStream::connect(addr).unwrap();
        write!(s, "GET {target} HTTP/1.1\r\nHost: x\r\n\r\n").unwrap();
        let mut reply = String::new();
        s.read_to_string(&mut reply).unwrap();
        reply
    }

    #[test]
    fn serves_files_with_their_type_and_refuses_to_leave_the_root() {
        let dir = tempfile::tempdir().unwrap();
        fs::write(dir.path().join("index.html"), "<p>hi</p>").unwrap();
        fs::write(dir.path().join("a b.wasm"), "\0asm").unwrap();
        let listener = bind(0).unwrap();
        let addr = listener.local_addr().unwrap();
        spawn(listener, dir.path().to_path_buf());

        let index = get(addr, "/?x=1#help/a");
        assert!(index.starts_with("HTTP/1.1 200 OK"), "{index}");
        assert!(index.contains("text/html") && index.ends_with("<p>hi</p>"), "{index}");
        let wasm = get(addr, "/a%20b.wasm");
        assert!(wasm.contains("Content-Type: application/wasm"), "{wasm}");
        assert!(get(addr, "/../etc/passwd").starts_with("HTTP/1.1 404"));
        assert!(get(addr, "/missing.js").starts_with("HTTP/1.1 404"));
        assert!(get(addr, "/%zz").starts_with("HTTP/1.1 404"));
    }
}
