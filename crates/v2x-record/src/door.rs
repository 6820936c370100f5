//! The live view's front door: a relay between the viewers and the Foxglove server,
//! which listens on loopback only. It bounds what viewers can cost a run:
//!
//! - at most [`DoorLimits::max_clients`] viewers at once; one more is answered
//!   `503 Service Unavailable` and counted;
//! - each viewer has its own queue of frames from the server, bounded in bytes
//!   ([`DoorLimits::queue_bytes`]): when it is full, the oldest message and time frames
//!   are dropped and counted (control frames, such as channel advertisements, are never
//!   dropped; a viewer whose control frames alone overflow the queue is disconnected);
//! - a viewer that takes no byte for [`DoorLimits::idle_timeout`] while frames wait is
//!   disconnected and counted.
//!
//! The relay reads the server's WebSocket frames (RFC 6455 § 5.2: unmasked, unfragmented,
//! as the server sends them) only to find where each ends and whether it is droppable
//! (a binary frame whose first byte is the Foxglove opcode of message data or time);
//! what a viewer sends goes to the server unchanged. The run itself never waits for a
//! viewer: the server queues without blocking, and the relay drains it at once.

use std::collections::VecDeque;
use std::io::{ErrorKind, Read, Write};
use std::net::{Shutdown, SocketAddr, TcpListener, TcpStream};
use std::sync::atomic::{AtomicBool, AtomicU64, AtomicUsize, Ordering};
use std::sync::{Arc, Condvar, Mutex};
use std::time::Duration;

/// What the front door allows.
#[derive(Debug, Clone, Copy)]
pub struct DoorLimits {
    /// Viewers at once [clients].
    pub max_clients: usize,
    /// A viewer's queue of frames not yet written to it [bytes].
    pub queue_bytes: usize,
    /// A viewer that takes no byte for this long, while frames wait, is disconnected.
    pub idle_timeout: Duration,
}

impl Default for DoorLimits {
    fn default() -> Self {
        DoorLimits { max_clients: 8, queue_bytes: 4 << 20, idle_timeout: Duration::from_secs(10) }
    }
}

/// What the front door did (counters, read at the end of a run).
#[derive(Debug, Default)]
pub struct DoorStats {
    /// Viewers connected [clients].
    pub clients: AtomicU64,
    /// Viewers refused: over `max_clients` [clients].
    pub refused: AtomicU64,
    /// Viewers disconnected for not reading, or for control frames over the queue [clients].
    pub disconnected: AtomicU64,
    /// Frames dropped from full viewer queues (oldest first) [frames].
    pub dropped_frames: AtomicU64,
    /// Frames written to viewers [frames].
    pub frames: AtomicU64,
}

impl DoorStats {
    fn add(c: &AtomicU64) -> u64 {
        c.fetch_add(1, Ordering::Relaxed) + 1
    }
}

/// The front door, listening until dropped.
pub struct Door {
    addr: SocketAddr,
    stop: Arc<AtomicBool>,
    stats: Arc<DoorStats>,
    accept: Option<std::thread::JoinHandle<()>>,
}

/// A log line for the n-th event of a kind: the first five, then every thousandth.
fn noisy(n: u64) -> bool {
    n <= 5 || n % 1000 == 0
}

impl Door {
    /// Listen on `host:port` (port 0: any free port) and relay each viewer to the
    /// server on `127.0.0.1:inner_port`.
    pub fn open(host: &str, port: u16, inner_port: u16, limits: DoorLimits) -> std::io::Result<Door> {
        let listener = TcpListener::bind((host, port))?;
        listener.set_nonblocking(true)?;
        let addr = listener.local_addr()?;
        let stop = Arc::new(AtomicBool::new(false));
        let stats = Arc::new(DoorStats::default());
        let (s, st) = (stop.clone(), stats.clone());
        let accept = std::thread::Builder::new()
            .name("live-door".into())
            .spawn(move || accept_loop(&listener, inner_port, limits, &s, &st))?;
        Ok(Door { addr, stop, stats, accept: Some(accept) })
    }

    /// Where it listens.
    pub fn addr(&self) -> SocketAddr {
        self.addr
    }

    /// Its counters.
    pub fn stats(&self) -> &DoorStats {
        &self.stats
    }
}

impl Drop for Door {
    fn drop(&mut self) {
        self.stop.store(true, Ordering::Relaxed);
        if let Some(t) = self.accept.take() {
            let _ = t.join();
        }
    }
}

fn accept_loop(
    listener: &TcpListener,
    inner_port: u16,
    limits: DoorLimits,
    stop: &Arc<AtomicBool>,
    stats: &Arc<DoorStats>,
) {
    let active = Arc::new(AtomicUsize::new(0));
    while !stop.load(Ordering::Relaxed) {
        let (mut client, peer) = match listener.accept() {
            Ok(c) => c,
            Err(e) if e.kind() == ErrorKind::WouldBlock => {
                std::thread::sleep(Duration::from_millis(20));
                continue;
            }
            Err(e) => {
                tracing::warn!("live view: accepting a viewer failed: {e}");
                std::thread::sleep(Duration::from_millis(100));
                continue;
            }
        };
        if active.load(Ordering::Relaxed) >= limits.max_clients {
            let n = DoorStats::add(&stats.refused);
            if noisy(n) {
                tracing::warn!(
                    "live view: viewer {peer} refused, {} already connected (--foxglove-max-clients; {n} refused so far)",
                    limits.max_clients
                );
            }
            let _ = client.set_nonblocking(false);
            let _ = client.set_write_timeout(Some(Duration::from_millis(200)));
            let _ =
                client.write_all(b"HTTP/1.1 503 Service Unavailable\r\nContent-Length: 0\r\nConnection: close\r\n\r\n");
            let _ = client.shutdown(Shutdown::Both);
            continue;
        }
        let server = match TcpStream::connect(("127.0.0.1", inner_port)) {
            Ok(s) => s,
            Err(e) => {
                tracing::warn!("live view: the server refused viewer {peer}: {e}");
                continue;
            }
        };
        DoorStats::add(&stats.clients);
        active.fetch_add(1, Ordering::Relaxed);
        let (a, st, stop) = (active.clone(), stats.clone(), stop.clone());
        let spawned = std::thread::Builder::new().name("live-viewer".into()).spawn(move || {
            relay(client, server, peer, limits, &st, &stop);
            a.fetch_sub(1, Ordering::Relaxed);
        });
        if spawned.is_err() {
            active.fetch_sub(1, Ordering::Relaxed);
        }
    }
}

/// A viewer's queue: frames from the server not yet written to it.
#[derive(Default)]
struct Queue {
    frames: VecDeque<(Vec<u8>, bool)>,
    bytes: usize,
    closed: bool,
}

type Shared = Arc<(Mutex<Queue>, Condvar)>;

/// Relay one viewer until either side closes (or the door stops).
fn relay(
    client: TcpStream,
    server: TcpStream,
    peer: SocketAddr,
    limits: DoorLimits,
    stats: &Arc<DoorStats>,
    stop: &Arc<AtomicBool>,
) {
    let _ = client.set_nonblocking(false);
    // Both legs without Nagle: small frames each way must not wait for an ACK.
    let _ = client.set_nodelay(true);
    let _ = server.set_nodelay(true);
    let _ = client.set_write_timeout(Some(limits.idle_timeout));
    let (Ok(mut client_r), Ok(server_w), Ok(server_r), Ok(client_c)) =
        (client.try_clone(), server.try_clone(), server.try_clone(), client.try_clone())
    else {
        return;
    };
    let q: Shared = Arc::default();
    // Viewer → server: unchanged.
    let up = std::thread::spawn(move || {
        let mut server_w = server_w;
        let _ = std::io::copy(&mut client_r, &mut server_w);
        let _ = server_w.shutdown(Shutdown::Both);
    });
    // Server → queue: framed, the oldest droppable frames dropped when it is full.
    let (q2, st2) = (q.clone(), stats.clone());
    let down = std::thread::spawn(move || {
        let mut r = std::io::BufReader::with_capacity(64 << 10, server_r);
        if let Err(e) = read_frames(&mut r, &q2, limits.queue_bytes, &st2, peer) {
            tracing::debug!("live view: viewer {peer}: the server's side ended: {e}");
        }
        let (m, cv) = &*q2;
        if let Ok(mut g) = m.lock() {
            g.closed = true;
        }
        cv.notify_all();
    });
    write_frames(client, &q, limits, stats, stop, peer);
    let _ = client_c.shutdown(Shutdown::Both);
    let _ = server.shutdown(Shutdown::Both);
    {
        let (m, cv) = &*q;
        if let Ok(mut g) = m.lock() {
            g.closed = true;
        }
        cv.notify_all();
    }
    let _ = up.join();
    let _ = down.join();
}

/// Write queued frames to the viewer until the queue closes; a write that makes no
/// progress for the idle timeout disconnects it.
fn write_frames(
    mut client: TcpStream,
    q: &Shared,
    limits: DoorLimits,
    stats: &DoorStats,
    stop: &AtomicBool,
    peer: SocketAddr,
) {
    let (m, cv) = &**q;
    loop {
        let frame = {
            let Ok(mut g) = m.lock() else { return };
            loop {
                if let Some((f, _)) = g.frames.pop_front() {
                    g.bytes -= f.len();
                    break f;
                }
                if g.closed || stop.load(Ordering::Relaxed) {
                    return;
                }
                g = match cv.wait_timeout(g, Duration::from_millis(200)) {
                    Ok((g, _)) => g,
                    Err(_) => return,
                };
            }
        };
        match client.write_all(&frame) {
            Ok(()) => {
                stats.frames.fetch_add(1, Ordering::Relaxed);
            }
            Err(e) => {
                tracing::debug!("live view: viewer {peer}: writing failed: {e} ({:?})", e.kind());
                if matches!(e.kind(), ErrorKind::WouldBlock | ErrorKind::TimedOut) {
                    let n = DoorStats::add(&stats.disconnected);
                    if noisy(n) {
                        tracing::warn!(
                            "live view: viewer {peer} disconnected: it read nothing for {:.1} s (--foxglove-idle-timeout)",
                            limits.idle_timeout.as_secs_f64()
                        );
                    }
                }
                return;
            }
        }
    }
}

/// Foxglove's binary opcodes of message data and time: the frames a viewer can lose.
const DROPPABLE_OPCODES: [u8; 2] = [0x01, 0x02];

/// Read the server's handshake response, then its frames, into the viewer's queue.
fn read_frames(
    r: &mut impl Read,
    q: &Shared,
    queue_bytes: usize,
    stats: &DoorStats,
    peer: SocketAddr,
) -> std::io::Result<()> {
    // The HTTP response of the handshake: up to the empty line (bounded).
    let mut head = Vec::new();
    let mut b = [0u8; 1];
    while !head.ends_with(b"\r\n\r\n") {
        r.read_exact(&mut b)?;
        head.push(b[0]);
        if head.len() > 16 << 10 {
            return Err(std::io::Error::new(ErrorKind::InvalidData, "handshake response over 16 KiB"));
        }
    }
    push(q, head, false, queue_bytes, stats, peer)?;
    loop {
        let frame = read_frame(r)?;
        let droppable = frame_droppable(&frame);
        push(q, frame, droppable, queue_bytes, stats, peer)?;
    }
}

/// One WebSocket frame, header and payload, as read.
fn read_frame(r: &mut impl Read) -> std::io::Result<Vec<u8>> {
    let mut h = [0u8; 2];
    r.read_exact(&mut h)?;
    let mut frame = h.to_vec();
    let len = match h[1] & 0x7f {
        126 => {
            let mut e = [0u8; 2];
            r.read_exact(&mut e)?;
            frame.extend_from_slice(&e);
            u64::from(u16::from_be_bytes(e))
        }
        127 => {
            let mut e = [0u8; 8];
            r.read_exact(&mut e)?;
            frame.extend_from_slice(&e);
            u64::from_be_bytes(e)
        }
        n => u64::from(n),
    };
    let masked = h[1] & 0x80 != 0;
    let extra = if masked { 4 } else { 0 };
    // Nothing the server sends is this large; a bound keeps a bug from becoming memory.
    if len > 256 << 20 {
        return Err(std::io::Error::new(ErrorKind::InvalidData, format!("a frame of {len} bytes")));
    }
    let start = frame.len();
    frame.resize(start + extra + len as usize, 0);
    r.read_exact(&mut frame[start..])?;
    Ok(frame)
}

/// Whether a frame may be dropped: a final, unmasked binary frame of message data or time.
fn frame_droppable(frame: &[u8]) -> bool {
    if frame.len() < 3 || frame[0] != 0x82 || frame[1] & 0x80 != 0 {
        return false;
    }
    let offset = match frame[1] & 0x7f {
        126 => 4,
        127 => 10,
        _ => 2,
    };
    frame.get(offset).is_some_and(|op| DROPPABLE_OPCODES.contains(op))
}

fn push(
    q: &Shared,
    frame: Vec<u8>,
    droppable: bool,
    queue_bytes: usize,
    stats: &DoorStats,
    peer: SocketAddr,
) -> std::io::Result<()> {
    let (m, cv) = &**q;
    let mut g = m.lock().map_err(|_| std::io::Error::other("poisoned"))?;
    if g.closed {
        return Err(std::io::Error::other("closed"));
    }
    g.bytes += frame.len();
    g.frames.push_back((frame, droppable));
    let mut dropped = 0u64;
    while g.bytes > queue_bytes {
        let Some(k) = g.frames.iter().position(|(_, d)| *d) else { break };
        if let Some((f, _)) = g.frames.remove(k) {
            g.bytes -= f.len();
            dropped += 1;
        }
    }
    if dropped > 0 {
        let before = stats.dropped_frames.fetch_add(dropped, Ordering::Relaxed);
        if before == 0 {
            tracing::warn!("live view: viewer {peer} falls behind: its oldest messages are dropped (counted in the run's live view line)");
        }
    }
    if g.bytes > 2 * queue_bytes {
        g.closed = true;
        drop(g);
        cv.notify_all();
        let n = DoorStats::add(&stats.disconnected);
        if noisy(n) {
            tracing::warn!("live view: viewer {peer} disconnected: its control messages alone overflow its queue");
        }
        return Err(std::io::Error::other("overflow"));
    }
    drop(g);
    cv.notify_one();
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn frame(opcode: u8, payload: &[u8]) -> Vec<u8> {
        let mut f = vec![0x80 | opcode];
        match payload.len() {
            n if n < 126 => f.push(n as u8),
            n if n <= 0xffff => {
                f.push(126);
                f.extend_from_slice(&(n as u16).to_be_bytes());
            }
            n => {
                f.push(127);
                f.extend_from_slice(&(n as u64).to_be_bytes());
            }
        }
        f.extend_from_slice(payload);
        f
    }

    #[test]
    fn frames_are_read_whole_and_only_data_and_time_are_droppable() {
        let big = vec![0x01; 70_000];
        let mid = vec![0x02; 300];
        let head = b"HTTP/1.1 101 Switching Protocols\r\nUpgrade: websocket\r\n\r\n";
        let mut stream = head.to_vec();
        let frames = [
            frame(2, &[0x01, 9, 9]),
            frame(1, br#"{"op":"advertise"}"#),
            frame(2, &big),
            frame(2, &mid),
            frame(2, &[0x03, 1]),
        ];
        for f in &frames {
            stream.extend_from_slice(f);
        }
        let mut r = std::io::Cursor::new(stream);
        let mut h = vec![0u8; head.len()];
        r.read_exact(&mut h).unwrap();
        for f in &frames {
            assert_eq!(&read_frame(&mut r).unwrap(), f);
        }
        let d: Vec<bool> = frames.iter().map(|f| frame_droppable(f)).collect();
        assert_eq!(d, [true, false, true, true, false]);
    }

    #[test]
    fn a_full_queue_drops_the_oldest_data_and_keeps_control() {
        let q: Shared = Arc::default();
        let stats = DoorStats::default();
        let peer: SocketAddr = "127.0.0.1:1".parse().unwrap();
        push(&q, frame(1, b"advertise"), false, 100, &stats, peer).unwrap();
        for k in 0..10u8 {
            push(&q, frame(2, &[0x01, k, 0, 0, 0, 0, 0, 0, 0, 0]), true, 100, &stats, peer).unwrap();
        }
        let g = q.0.lock().unwrap();
        assert!(g.bytes <= 100, "{}", g.bytes);
        assert!(!g.frames[0].1, "the control frame stays first");
        // The newest data frame is kept; the oldest went first.
        assert_eq!(g.frames.back().unwrap().0[3], 9);
        assert_eq!(g.frames[1].0[3], 10 - (g.frames.len() as u8 - 1));
        assert_eq!(stats.dropped_frames.load(Ordering::Relaxed), 10 - (g.frames.len() as u64 - 1));
    }

    #[test]
    fn control_frames_alone_over_the_queue_disconnect() {
        let q: Shared = Arc::default();
        let stats = DoorStats::default();
        let peer: SocketAddr = "127.0.0.1:1".parse().unwrap();
        let r = (0..10).map(|_| push(&q, frame(1, &[b'x'; 40]), false, 100, &stats, peer)).find(Result::is_err);
        assert!(r.is_some());
        assert_eq!(stats.disconnected.load(Ordering::Relaxed), 1);
    }
}
