//! A TraCI client: the subset of SUMO's Traffic Control Interface that v2x-emu needs,
//! written against the documented protocol (<https://sumo.dlr.de/docs/TraCI/Protocol.html>)
//! and tested against the pinned `sumo` (no maintained Rust TraCI crate exists).
//!
//! The subset: the version handshake (`getVersion`, 0x00), stepping (`simulationStep`,
//! 0x02), the departed and arrived vehicles (a simulation variable subscription, 0xdb),
//! each vehicle's position, speed and angle (a vehicle variable subscription, 0xd4),
//! `vehicle.moveToXY` (0xc4 / 0xb4) and `close` (0x7f).
//!
//! The client speaks to one `sumo` that it started itself, on 127.0.0.1: SUMO waits for
//! it (`--remote-port`) and simulates only when told to step, so the caller is the
//! master clock. A connection that ends is SUMO gone: the error names how it ended
//! (its exit status or the signal that killed it) and the instant it reached.

use std::io::{Read, Write};
use std::net::TcpStream;
use std::os::unix::process::CommandExt;
use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

/// The TraCI API version that the pinned SUMO (1.28.0) speaks, and this client's subset
/// was written and tested against.
pub const API_VERSION: i32 = 22;

const CMD_GETVERSION: u8 = 0x00;
const CMD_SIMSTEP: u8 = 0x02;
const CMD_GET_SIM_VARIABLE: u8 = 0xab;
const RESPONSE_GET_SIM_VARIABLE: u8 = 0xbb;
const VAR_NET_BOUNDING_BOX: u8 = 0x7c;
const TYPE_POLYGON: u8 = 0x06;
const CMD_CLOSE: u8 = 0x7f;
const CMD_SET_VEHICLE_VARIABLE: u8 = 0xc4;
const CMD_SUBSCRIBE_VEHICLE_VARIABLE: u8 = 0xd4;
const CMD_SUBSCRIBE_SIM_VARIABLE: u8 = 0xdb;
const RESPONSE_SUBSCRIBE_VEHICLE_VARIABLE: u8 = 0xe4;
const RESPONSE_SUBSCRIBE_SIM_VARIABLE: u8 = 0xeb;
const VAR_SPEED: u8 = 0x40;
const VAR_POSITION: u8 = 0x42;
const VAR_ANGLE: u8 = 0x43;
const VAR_DEPARTED_VEHICLES_IDS: u8 = 0x74;
const VAR_ARRIVED_VEHICLES_IDS: u8 = 0x7a;
const MOVE_TO_XY: u8 = 0xb4;
const TYPE_POSITION_2D: u8 = 0x01;
const TYPE_BYTE: u8 = 0x08;
const TYPE_INTEGER: u8 = 0x09;
const TYPE_DOUBLE: u8 = 0x0b;
const TYPE_STRING: u8 = 0x0c;
const TYPE_STRINGLIST: u8 = 0x0e;
const TYPE_COMPOUND: u8 = 0x0f;
/// Subscription begin and end meaning "always" (SUMO's INVALID_DOUBLE_VALUE).
const ALWAYS: f64 = -1_073_741_824.0;
/// The largest message this client accepts [bytes] (a step of 100 000 vehicles is
/// about 6 MB).
const MAX_MESSAGE: usize = 256 << 20;

/// Why TraCI failed.
#[derive(Debug, thiserror::Error)]
pub enum TraciError {
    /// SUMO could not be started.
    #[error("SUMO could not be started ({0}): {1}")]
    Start(String, String),
    /// The connection ended: SUMO exited or was killed.
    #[error("SUMO ended during the run, at trace time {at_s} s ({status}){}", if .stderr.is_empty() { String::new() } else { format!(": {}", .stderr) })]
    Died {
        /// The last instant SUMO completed [s].
        at_s: f64,
        /// Its exit status, or the signal that killed it.
        status: String,
        /// Its last lines.
        stderr: String,
    },
    /// SUMO speaks another TraCI version.
    #[error("SUMO speaks TraCI API version {got} ({ident}); this client speaks {API_VERSION} (SUMO 1.28.0: pip install eclipse-sumo==1.28.0)")]
    Version {
        /// Its API version.
        got: i32,
        /// Its identifier ("SUMO 1.28.0").
        ident: String,
    },
    /// SUMO refused a command.
    #[error("SUMO refused {cmd}: {what}")]
    Refused {
        /// The command.
        cmd: String,
        /// SUMO's message.
        what: String,
    },
    /// A message SUMO sent does not parse.
    #[error("malformed TraCI message ({0})")]
    Malformed(String),
}

/// A vehicle's state after a step, in the network's frame.
#[derive(Debug, Clone, PartialEq)]
pub struct VehicleState {
    /// SUMO's vehicle id.
    pub id: String,
    /// x of its front bumper [m].
    pub x_m: f64,
    /// y of its front bumper [m].
    pub y_m: f64,
    /// SUMO's angle: degrees clockwise from north [deg].
    pub angle_deg: f64,
    /// Speed [m/s].
    pub speed_mps: f64,
}

/// A live SUMO, driven over TraCI.
#[derive(Debug)]
pub struct Traci {
    sock: TcpStream,
    child: Child,
    /// SUMO's stderr, kept in a file so that its last lines can be quoted.
    log: std::path::PathBuf,
    /// The instant SUMO completed last [s].
    time_s: f64,
    step_s: f64,
    /// The vehicles subscribed to, in departure order.
    vehicles: Vec<String>,
}

impl Traci {
    /// Start `sumo` (`SUMO_BINARY` or the PATH's) on `cfg` with `step_s` steps from the
    /// configuration's begin `begin_s` to `end_s` (SUMO ends there), listening on a
    /// free port of 127.0.0.1, and connect: the version is checked and the departed and
    /// arrived vehicles are subscribed to. `log` receives SUMO's stderr.
    pub fn start(
        sumo: &str,
        cfg: &Path,
        (begin_s, end_s): (f64, f64),
        step_s: f64,
        log: &Path,
    ) -> Result<Traci, TraciError> {
        let port =
            free_port().map_err(|e| TraciError::Start(sumo.into(), format!("no free port on 127.0.0.1: {e}")))?;
        let err = std::fs::File::create(log)
            .map_err(|e| TraciError::Start(sumo.into(), format!("{}: {e}", log.display())))?;
        let mut child = Command::new(sumo)
            .arg("-c")
            .arg(cfg)
            .args(["--remote-port", &port.to_string(), "--num-clients", "1", "--step-length", &format!("{step_s}")])
            .args(["--end", &format!("{end_s}")])
            .args(["--no-step-log", "true", "--duration-log.disable", "true"])
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(err)
            // A group of its own, so that ending it ends a launcher's child too (the
            // wheel's `sumo` on the PATH is a Python launcher that runs the program).
            .process_group(0)
            .spawn()
            .map_err(|e| TraciError::Start(sumo.into(), e.to_string()))?;
        let sock = match connect(port, &mut child, Duration::from_secs(30)) {
            Ok(s) => s,
            Err(Ok(status)) => {
                return Err(TraciError::Died { at_s: begin_s, status: describe(status), stderr: tail(log) })
            }
            Err(Err(e)) => {
                kill_group(&mut child);
                let _ = child.wait();
                return Err(TraciError::Start(sumo.into(), e));
            }
        };
        let mut t = Traci { sock, child, log: log.to_path_buf(), time_s: begin_s, step_s, vehicles: Vec::new() };
        t.sock.set_nodelay(true).ok();
        let (got, ident) = t.version()?;
        if got != API_VERSION {
            return Err(TraciError::Version { got, ident });
        }
        let mut p = Vec::new();
        subscription(&mut p, "", &[VAR_DEPARTED_VEHICLES_IDS, VAR_ARRIVED_VEHICLES_IDS]);
        let r = t.exchange(CMD_SUBSCRIBE_SIM_VARIABLE, &p, "simulation.subscribe")?;
        let mut rd = Rd::new(&r);
        read_subscription(&mut rd, &mut |_, _, _| Ok(()))?;
        Ok(t)
    }

    /// The last instant SUMO completed [s].
    pub fn time_s(&self) -> f64 {
        self.time_s
    }

    /// The vehicles on the roads after the last step, in departure order.
    pub fn vehicles(&self) -> &[String] {
        &self.vehicles
    }

    /// The network's boundary (`simulation.getNetBoundary`): min x, min y, max x, max y
    /// [m].
    pub fn net_boundary(&mut self) -> Result<[f64; 4], TraciError> {
        let mut p = vec![VAR_NET_BOUNDING_BOX];
        put_str(&mut p, "");
        let r = self.exchange(CMD_GET_SIM_VARIABLE, &p, "simulation.getNetBoundary")?;
        let mut rd = Rd::new(&r);
        let id = rd.command_header()?;
        let (var, _obj, ty) = (rd.u8()?, rd.string()?, rd.u8()?);
        if id != RESPONSE_GET_SIM_VARIABLE || var != VAR_NET_BOUNDING_BOX || ty != TYPE_POLYGON {
            return Err(TraciError::Malformed(format!(
                "simulation.getNetBoundary answered with command {id:#04x}, variable {var:#04x}, type {ty:#04x}"
            )));
        }
        let n = rd.u8()?;
        let mut b = [f64::INFINITY, f64::INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY];
        for _ in 0..n {
            let (x, y) = (rd.f64()?, rd.f64()?);
            b = [b[0].min(x), b[1].min(y), b[2].max(x), b[3].max(y)];
        }
        if n < 2 || !b.iter().all(|v| v.is_finite()) {
            return Err(TraciError::Malformed(format!("a network boundary of {n} points: {b:?}")));
        }
        Ok(b)
    }

    /// SUMO's API version and identifier.
    fn version(&mut self) -> Result<(i32, String), TraciError> {
        let r = self.exchange(CMD_GETVERSION, &[], "getVersion")?;
        let mut rd = Rd::new(&r);
        let id = rd.command_header()?;
        if id != CMD_GETVERSION {
            return Err(TraciError::Malformed(format!("getVersion answered with command {id:#04x}")));
        }
        Ok((rd.i32()?, rd.string()?))
    }

    /// Simulate one step: the vehicles on the roads after it, in departure order (the
    /// state SUMO's FCD output gives for the step's instant).
    pub fn step(&mut self) -> Result<Vec<VehicleState>, TraciError> {
        let at = self.time_s;
        let r = self.exchange(CMD_SIMSTEP, &(at + self.step_s).to_be_bytes(), "simulationStep")?;
        let mut rd = Rd::new(&r);
        let n = rd.i32()?;
        if n < 0 {
            return Err(TraciError::Malformed(format!("{n} subscription results")));
        }
        let (mut departed, mut arrived) = (Vec::new(), Vec::new());
        let mut states: std::collections::HashMap<String, VehicleState> = std::collections::HashMap::new();
        for _ in 0..n {
            read_subscription(&mut rd, &mut |kind, obj, vars| {
                match kind {
                    RESPONSE_SUBSCRIBE_SIM_VARIABLE => {
                        for (var, v) in vars {
                            match (var, v) {
                                (VAR_DEPARTED_VEHICLES_IDS, Value::Strings(s)) => departed = s,
                                (VAR_ARRIVED_VEHICLES_IDS, Value::Strings(s)) => arrived = s,
                                _ => {}
                            }
                        }
                    }
                    RESPONSE_SUBSCRIBE_VEHICLE_VARIABLE => {
                        states.insert(obj.to_string(), state(obj, vars)?);
                    }
                    _ => {}
                }
                Ok(())
            })?;
        }
        self.time_s = at + self.step_s;
        // A vehicle that arrived has no state any more; one that departed is subscribed
        // to, which answers with its state now.
        self.vehicles.retain(|v| !arrived.contains(v));
        for id in departed {
            if arrived.contains(&id) {
                continue;
            }
            let mut p = Vec::new();
            subscription(&mut p, &id, &[VAR_POSITION, VAR_SPEED, VAR_ANGLE]);
            let r = self.exchange(CMD_SUBSCRIBE_VEHICLE_VARIABLE, &p, "vehicle.subscribe")?;
            let mut rd = Rd::new(&r);
            read_subscription(&mut rd, &mut |_, obj, vars| {
                states.insert(obj.to_string(), state(obj, vars)?);
                Ok(())
            })?;
            self.vehicles.push(id);
        }
        let mut out = Vec::with_capacity(self.vehicles.len());
        for v in &self.vehicles {
            if let Some(s) = states.remove(v) {
                out.push(s);
            }
        }
        Ok(out)
    }

    /// Move vehicle `id` to (x, y) in the network's frame, heading `angle_deg` (SUMO's
    /// angle), onto the nearest road (`keepRoute` 2: any lane, the route rebuilt):
    /// SUMO's traffic reacts to it from the next step on.
    pub fn move_to_xy(&mut self, id: &str, x_m: f64, y_m: f64, angle_deg: f64) -> Result<(), TraciError> {
        let mut p = vec![MOVE_TO_XY];
        put_str(&mut p, id);
        p.push(TYPE_COMPOUND);
        p.extend(7i32.to_be_bytes());
        p.push(TYPE_STRING);
        put_str(&mut p, "");
        p.push(TYPE_INTEGER);
        p.extend((-1i32).to_be_bytes());
        for v in [x_m, y_m, angle_deg] {
            p.push(TYPE_DOUBLE);
            p.extend(v.to_be_bytes());
        }
        p.extend([TYPE_BYTE, 2]);
        p.push(TYPE_DOUBLE);
        p.extend(100.0f64.to_be_bytes());
        self.exchange(CMD_SET_VEHICLE_VARIABLE, &p, &format!("vehicle.moveToXY({id})")).map(|_| ())
    }

    /// End the session: SUMO finishes and exits.
    pub fn close(mut self) -> Result<(), TraciError> {
        self.exchange(CMD_CLOSE, &[], "close")?;
        let deadline = Instant::now() + Duration::from_secs(10);
        while Instant::now() < deadline {
            if let Ok(Some(_)) = self.child.try_wait() {
                return Ok(());
            }
            std::thread::sleep(Duration::from_millis(10));
        }
        kill_group(&mut self.child);
        let _ = self.child.wait();
        Ok(())
    }

    /// SUMO's CPU time so far, user and system, of the process started and its
    /// descendants [s] (from Linux's /proc, in clock ticks of 10 ms; None where it
    /// cannot be read).
    pub fn sumo_cpu_s(&self) -> Option<f64> {
        cpu_ticks(self.child.id(), 0).map(|t| t as f64 / 100.0)
    }

    /// Send one command and read SUMO's answer: what follows its status, or why not.
    fn exchange(&mut self, id: u8, payload: &[u8], what: &str) -> Result<Vec<u8>, TraciError> {
        let mut cmd = Vec::with_capacity(payload.len() + 10);
        let len = payload.len() + 2;
        if len <= 255 {
            cmd.push(len as u8);
        } else {
            cmd.push(0);
            cmd.extend(((len + 4) as i32).to_be_bytes());
        }
        cmd.push(id);
        cmd.extend_from_slice(payload);
        let mut msg = ((cmd.len() + 4) as i32).to_be_bytes().to_vec();
        msg.extend(cmd);
        if self.sock.write_all(&msg).is_err() {
            return Err(self.died());
        }
        let mut head = [0u8; 4];
        if self.sock.read_exact(&mut head).is_err() {
            return Err(self.died());
        }
        let total = i32::from_be_bytes(head);
        if total < 4 || total as usize > MAX_MESSAGE {
            return Err(TraciError::Malformed(format!("a message of {total} bytes")));
        }
        let mut body = vec![0u8; total as usize - 4];
        if self.sock.read_exact(&mut body).is_err() {
            return Err(self.died());
        }
        let mut rd = Rd::new(&body);
        let len = rd.u8()?;
        let (cmd_id, result) = (rd.u8()?, rd.u8()?);
        let desc = rd.string()?;
        if len == 0 {
            return Err(TraciError::Malformed("a status with an extended length".into()));
        }
        if cmd_id != id {
            return Err(TraciError::Malformed(format!("the answer to {what} is for command {cmd_id:#04x}")));
        }
        if result != 0 {
            return Err(TraciError::Refused { cmd: what.to_string(), what: desc });
        }
        Ok(body[rd.i..].to_vec())
    }

    /// The connection ended: how SUMO ended.
    fn died(&mut self) -> TraciError {
        let deadline = Instant::now() + Duration::from_secs(5);
        let status = loop {
            match self.child.try_wait() {
                Ok(Some(s)) => break describe(s),
                _ if Instant::now() > deadline => {
                    kill_group(&mut self.child);
                    break "it closed the connection and was then stopped".to_string();
                }
                _ => std::thread::sleep(Duration::from_millis(10)),
            }
        };
        TraciError::Died { at_s: self.time_s, status, stderr: tail(&self.log) }
    }
}

impl Drop for Traci {
    fn drop(&mut self) {
        if let Ok(None) = self.child.try_wait() {
            kill_group(&mut self.child);
        }
        let _ = self.child.wait();
    }
}

/// Kill SUMO's process group (SUMO and, under a launcher, the launcher).
fn kill_group(child: &mut Child) {
    let group = format!("-{}", child.id());
    let killed = Command::new("kill").args(["-KILL", "--", &group]).stderr(Stdio::null()).status();
    if !killed.is_ok_and(|s| s.success()) {
        let _ = child.kill();
    }
}

/// The user and system clock ticks of process `pid` and its descendants.
fn cpu_ticks(pid: u32, depth: u32) -> Option<u64> {
    let stat = std::fs::read_to_string(format!("/proc/{pid}/stat")).ok()?;
    // The fields after the command name (which may hold spaces) in parentheses.
    let rest = stat.get(stat.rfind(')')? + 2..)?;
    let f: Vec<&str> = rest.split(' ').collect();
    let mut ticks = f.get(11)?.parse::<u64>().ok()? + f.get(12)?.parse::<u64>().ok()?;
    if depth < 4 {
        let tasks = std::fs::read_dir(format!("/proc/{pid}/task")).ok()?;
        for t in tasks.flatten() {
            let children = std::fs::read_to_string(t.path().join("children")).unwrap_or_default();
            for c in children.split_whitespace().filter_map(|c| c.parse().ok()) {
                ticks += cpu_ticks(c, depth + 1).unwrap_or(0);
            }
        }
    }
    Some(ticks)
}

/// An exit status in words.
pub fn describe(s: std::process::ExitStatus) -> String {
    use std::os::unix::process::ExitStatusExt;
    match s.code() {
        Some(c) => format!("exit status {c}"),
        None => format!("killed by signal {}", s.signal().unwrap_or(0)),
    }
}

/// The last lines of a log, joined.
pub fn tail(log: &Path) -> String {
    let text = std::fs::read_to_string(log).unwrap_or_default();
    let lines: Vec<&str> = text.lines().filter(|l| !l.trim().is_empty()).collect();
    lines[lines.len().saturating_sub(4)..].join(" | ")
}

fn free_port() -> std::io::Result<u16> {
    let l = std::net::TcpListener::bind(("127.0.0.1", 0))?;
    Ok(l.local_addr()?.port())
}

/// Connect to SUMO's TraCI server while it starts; if SUMO exits first (a refused
/// configuration), its exit status.
fn connect(
    port: u16,
    child: &mut Child,
    within: Duration,
) -> Result<TcpStream, Result<std::process::ExitStatus, String>> {
    let deadline = Instant::now() + within;
    loop {
        match TcpStream::connect(("127.0.0.1", port)) {
            Ok(s) => return Ok(s),
            Err(e) => {
                if let Ok(Some(status)) = child.try_wait() {
                    return Err(Ok(status));
                }
                if Instant::now() > deadline {
                    return Err(Err(format!("no TraCI server on 127.0.0.1:{port} within {within:?}: {e}")));
                }
                std::thread::sleep(Duration::from_millis(20));
            }
        }
    }
}

fn put_str(b: &mut Vec<u8>, s: &str) {
    b.extend((s.len() as i32).to_be_bytes());
    b.extend(s.as_bytes());
}

/// A subscription's payload: always, on `obj`, to `vars`.
fn subscription(p: &mut Vec<u8>, obj: &str, vars: &[u8]) {
    p.extend(ALWAYS.to_be_bytes());
    p.extend(ALWAYS.to_be_bytes());
    put_str(p, obj);
    p.push(vars.len() as u8);
    p.extend(vars);
}

/// A typed value of a subscription.
#[derive(Debug)]
enum Value {
    Double(f64),
    Pos(f64, f64),
    Strings(Vec<String>),
    Other,
}

fn state(obj: &str, vars: Vec<(u8, Value)>) -> Result<VehicleState, TraciError> {
    let mut s =
        VehicleState { id: obj.to_string(), x_m: f64::NAN, y_m: f64::NAN, angle_deg: f64::NAN, speed_mps: f64::NAN };
    for (var, v) in vars {
        match (var, v) {
            (VAR_POSITION, Value::Pos(x, y)) => (s.x_m, s.y_m) = (x, y),
            (VAR_SPEED, Value::Double(v)) => s.speed_mps = v,
            (VAR_ANGLE, Value::Double(v)) => s.angle_deg = v,
            (var, v) => return Err(TraciError::Malformed(format!("vehicle {obj}: variable {var:#04x} = {v:?}"))),
        }
    }
    if ![s.x_m, s.y_m, s.angle_deg, s.speed_mps].iter().all(|v| v.is_finite()) {
        return Err(TraciError::Malformed(format!("vehicle {obj}: a position, speed or angle missing or not finite")));
    }
    Ok(s)
}

type OnSub<'a> = dyn FnMut(u8, &str, Vec<(u8, Value)>) -> Result<(), TraciError> + 'a;

/// One subscription result: its kind, object and variables.
fn read_subscription(rd: &mut Rd, f: &mut OnSub) -> Result<(), TraciError> {
    let kind = rd.command_header()?;
    if !(0xe0..=0xef).contains(&kind) {
        return Err(TraciError::Malformed(format!("a subscription result of kind {kind:#04x}")));
    }
    let obj = rd.string()?;
    let n = rd.u8()?;
    let mut vars = Vec::with_capacity(n as usize);
    for _ in 0..n {
        let (var, status) = (rd.u8()?, rd.u8()?);
        let ty = rd.u8()?;
        let v = match ty {
            TYPE_DOUBLE => Value::Double(rd.f64()?),
            TYPE_POSITION_2D => Value::Pos(rd.f64()?, rd.f64()?),
            TYPE_STRINGLIST => {
                let k = rd.i32()?;
                if k < 0 {
                    return Err(TraciError::Malformed(format!("a list of {k} strings")));
                }
                let mut s = Vec::with_capacity((k as usize).min(1 << 16));
                for _ in 0..k {
                    s.push(rd.string()?);
                }
                Value::Strings(s)
            }
            TYPE_STRING => {
                let s = rd.string()?;
                if status != 0 {
                    return Err(TraciError::Refused { cmd: format!("variable {var:#04x} of {obj}"), what: s });
                }
                Value::Other
            }
            t => return Err(TraciError::Malformed(format!("variable {var:#04x} of {obj:?} has type {t:#04x}"))),
        };
        vars.push((var, v));
    }
    f(kind, &obj, vars)
}

/// A reader over a message's bytes; running off its end is a malformed message.
struct Rd<'a> {
    b: &'a [u8],
    i: usize,
}

impl<'a> Rd<'a> {
    fn new(b: &'a [u8]) -> Rd<'a> {
        Rd { b, i: 0 }
    }
    fn take(&mut self, n: usize) -> Result<&'a [u8], TraciError> {
        let s = self.b.get(self.i..self.i + n).ok_or_else(|| {
            TraciError::Malformed(format!("{n} bytes wanted at offset {} of {}", self.i, self.b.len()))
        })?;
        self.i += n;
        Ok(s)
    }
    fn u8(&mut self) -> Result<u8, TraciError> {
        Ok(self.take(1)?[0])
    }
    fn i32(&mut self) -> Result<i32, TraciError> {
        Ok(i32::from_be_bytes(self.take(4)?.try_into().unwrap_or_default()))
    }
    fn f64(&mut self) -> Result<f64, TraciError> {
        Ok(f64::from_be_bytes(self.take(8)?.try_into().unwrap_or_default()))
    }
    fn string(&mut self) -> Result<String, TraciError> {
        let n = self.i32()?;
        if n < 0 {
            return Err(TraciError::Malformed(format!("a string of {n} bytes")));
        }
        Ok(String::from_utf8_lossy(self.take(n as usize)?).into_owned())
    }
    /// A command's length (short or extended) and id.
    fn command_header(&mut self) -> Result<u8, TraciError> {
        if self.u8()? == 0 {
            self.i32()?;
        }
        self.u8()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_message_that_runs_short_is_malformed_not_a_panic() {
        let b = [0u8, 0, 0, 9, b'a'];
        let mut rd = Rd::new(&b);
        assert!(matches!(rd.string(), Err(TraciError::Malformed(_))));
        let neg = (-3i32).to_be_bytes();
        assert!(matches!(Rd::new(&neg).string(), Err(TraciError::Malformed(_))));
        let kinds = [5u8, 0x42];
        assert!(matches!(
            read_subscription(&mut Rd::new(&kinds), &mut |_, _, _| Ok(())),
            Err(TraciError::Malformed(_))
        ));
    }

    #[test]
    fn a_subscription_result_parses() {
        let mut b = vec![0u8];
        let mut body = vec![RESPONSE_SUBSCRIBE_VEHICLE_VARIABLE];
        put_str(&mut body, "v0");
        body.extend([2, VAR_POSITION, 0, TYPE_POSITION_2D]);
        body.extend(1.5f64.to_be_bytes());
        body.extend((-2.0f64).to_be_bytes());
        body.extend([VAR_SPEED, 0, TYPE_DOUBLE]);
        body.extend(13.0f64.to_be_bytes());
        b.extend(((body.len() + 5) as i32).to_be_bytes());
        b.extend(body);
        let mut got = None;
        read_subscription(&mut Rd::new(&b), &mut |k, o, v| {
            got = Some((k, o.to_string(), format!("{v:?}")));
            Ok(())
        })
        .unwrap();
        let (k, o, v) = got.unwrap();
        assert_eq!((k, o.as_str()), (RESPONSE_SUBSCRIBE_VEHICLE_VARIABLE, "v0"));
        assert!(v.contains("Pos(1.5, -2.0)") && v.contains("Double(13.0)"), "{v}");
    }
}
