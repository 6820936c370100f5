//! Mobility: Manhattan grid inside a circle (exact piecewise-linear motion) and static.
//!
//! A vehicle's position is exact at any instant from its last [`Kinematics`] report
//! (position, velocity, time). Turns and boundary reflections are events; there is no
//! position time step.

use crate::config::{BoundaryRule, VehicleConfig};
use crate::time::{SimDuration, SimTime};
use rand::Rng;
use rand_chacha::ChaCha8Rng;

/// Position and velocity of a node from an instant on, until the next report.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Kinematics {
    /// Instant of the report.
    pub t: SimTime,
    /// x position at `t` [m].
    pub x_m: f64,
    /// y position at `t` [m].
    pub y_m: f64,
    /// x velocity [m/s].
    pub vx_mps: f64,
    /// y velocity [m/s].
    pub vy_mps: f64,
}

impl Kinematics {
    /// A node at rest.
    pub fn fixed(x_m: f64, y_m: f64) -> Kinematics {
        Kinematics { t: SimTime::ZERO, x_m, y_m, vx_mps: 0.0, vy_mps: 0.0 }
    }
    /// Position at `t` (which should not precede the report) [m].
    #[inline]
    pub fn position_at(&self, t: SimTime) -> (f64, f64) {
        let dt = (t.0 as f64 - self.t.0 as f64) * 1e-9;
        (self.x_m + self.vx_mps * dt, self.y_m + self.vy_mps * dt)
    }
    /// Speed [m/s].
    pub fn speed_mps(&self) -> f64 {
        self.vx_mps.hypot(self.vy_mps)
    }
    /// Heading, counter-clockwise from +x [rad].
    pub fn heading_rad(&self) -> f64 {
        self.vy_mps.atan2(self.vx_mps)
    }
}

/// The street grid clipped to the circle.
#[derive(Debug, Clone, Copy)]
pub struct Grid {
    /// Radius of the area [m].
    pub radius_m: f64,
    /// Street spacing [m].
    pub spacing_m: f64,
}

impl Grid {
    /// Whether a grid point is inside (or on) the circle.
    pub fn inside(&self, x: f64, y: f64) -> bool {
        x * x + y * y <= self.radius_m * self.radius_m * (1.0 + 1e-12)
    }
    /// Indices k of the street lines k·g strictly inside the circle.
    pub fn line_indices(&self) -> std::ops::RangeInclusive<i64> {
        let kmax = ((self.radius_m / self.spacing_m) - 1e-12).floor() as i64;
        let kmax = if (kmax as f64 * self.spacing_m).abs() >= self.radius_m { kmax - 1 } else { kmax };
        -kmax..=kmax
    }
    /// Half length of the chord of the line at offset `c` from the centre [m].
    pub fn half_chord(&self, c: f64) -> f64 {
        (self.radius_m * self.radius_m - c * c).max(0.0).sqrt()
    }
    /// Whether a coordinate lies on a street line (within 1 mm).
    pub fn on_line(&self, v: f64) -> bool {
        let k = (v / self.spacing_m).round();
        (v - k * self.spacing_m).abs() < 1e-3
    }
    /// Whether a point lies on a street inside the circle (within 1 mm).
    pub fn on_street(&self, x: f64, y: f64) -> bool {
        (self.on_line(x) || self.on_line(y)) && x * x + y * y <= (self.radius_m + 1e-3).powi(2)
    }
    /// Whether two points share a street line (the `same-street` LOS rule).
    pub fn same_street(&self, a: (f64, f64), b: (f64, f64)) -> bool {
        ((a.0 - b.0).abs() < 1e-3 && self.on_line(a.0)) || ((a.1 - b.1).abs() < 1e-3 && self.on_line(a.1))
    }
    /// Total street length inside the circle [m].
    pub fn total_length_m(&self) -> f64 {
        2.0 * self.line_indices().map(|k| 2.0 * self.half_chord(k as f64 * self.spacing_m)).sum::<f64>()
    }
    /// The intersection nearest to a point that lies inside the circle.
    pub fn nearest_intersection(&self, x: f64, y: f64) -> (f64, f64) {
        let g = self.spacing_m;
        let mut best = (0.0, 0.0);
        let mut best_d = f64::INFINITY;
        let (i0, j0) = ((x / g).round() as i64, (y / g).round() as i64);
        for i in i0 - 2..=i0 + 2 {
            for j in j0 - 2..=j0 + 2 {
                let (px, py) = (i as f64 * g, j as f64 * g);
                let d = (px - x).hypot(py - y);
                if self.inside(px, py) && d < best_d {
                    best_d = d;
                    best = (px, py);
                }
            }
        }
        best
    }
    /// The default RSU sites: the intersections nearest (±R/2, ±R/2).
    pub fn default_rsu_sites(&self) -> Vec<(f64, f64)> {
        let h = self.radius_m / 2.0;
        [(h, h), (-h, h), (-h, -h), (h, -h)].iter().map(|&(x, y)| self.nearest_intersection(x, y)).collect()
    }
}

/// Turn and speed parameters of the Manhattan model.
#[derive(Debug, Clone)]
pub struct ManhattanParams {
    /// The grid.
    pub grid: Grid,
    /// Speed range [m/s].
    pub speed_min_mps: f64,
    /// Speed range [m/s].
    pub speed_max_mps: f64,
    /// Redraw the speed at each intersection.
    pub redraw_speed: bool,
    /// P(straight), P(left), P(right).
    pub p_turn: [f64; 3],
    /// Boundary rule.
    pub boundary: BoundaryRule,
}

impl ManhattanParams {
    /// From the config.
    pub fn new(grid: Grid, v: &VehicleConfig) -> ManhattanParams {
        ManhattanParams {
            grid,
            speed_min_mps: v.speed_min_mps,
            speed_max_mps: v.speed_max_mps,
            redraw_speed: v.redraw_speed_at_intersection,
            p_turn: [v.p_straight, v.p_left, v.p_right],
            boundary: v.boundary,
        }
    }
}

/// One vehicle moving on the Manhattan grid.
#[derive(Debug, Clone)]
pub struct Manhattan {
    pos: (f64, f64),
    dir: (i8, i8),
    speed_mps: f64,
    t0: SimTime,
    next_t: SimTime,
    next_pos: (f64, f64),
    next_is_intersection: bool,
    rng: ChaCha8Rng,
}

impl Manhattan {
    /// Place a vehicle uniformly over the street length, with a random direction and speed.
    pub fn place(p: &ManhattanParams, mut rng: ChaCha8Rng) -> Manhattan {
        let g = &p.grid;
        let total = g.total_length_m();
        let mut u = rng.random::<f64>() * total;
        let mut chosen = None;
        'outer: for horizontal in [true, false] {
            for k in g.line_indices() {
                let c = k as f64 * g.spacing_m;
                let len = 2.0 * g.half_chord(c);
                if u < len {
                    chosen = Some((horizontal, c, -g.half_chord(c) + u));
                    break 'outer;
                }
                u -= len;
            }
        }
        let (horizontal, c, s) = chosen.unwrap_or((true, 0.0, 0.0));
        let sign: i8 = if rng.random::<bool>() { 1 } else { -1 };
        let (pos, dir) = if horizontal { ((s, c), (sign, 0)) } else { ((c, s), (0, sign)) };
        let speed_mps = rng.random_range(p.speed_min_mps..=p.speed_max_mps);
        let mut m = Manhattan {
            pos,
            dir,
            speed_mps,
            t0: SimTime::ZERO,
            next_t: SimTime::ZERO,
            next_pos: pos,
            next_is_intersection: false,
            rng,
        };
        m.plan(p);
        m
    }

    /// Current kinematics.
    pub fn kinematics(&self) -> Kinematics {
        Kinematics {
            t: self.t0,
            x_m: self.pos.0,
            y_m: self.pos.1,
            vx_mps: f64::from(self.dir.0) * self.speed_mps,
            vy_mps: f64::from(self.dir.1) * self.speed_mps,
        }
    }

    /// Time of the next turn or reflection.
    pub fn next_event(&self) -> SimTime {
        self.next_t
    }

    /// Work out the next waypoint (intersection or boundary) and when it is reached.
    fn plan(&mut self, p: &ManhattanParams) {
        let g = &p.grid;
        let sp = g.spacing_m;
        let (dx, dy) = (f64::from(self.dir.0), f64::from(self.dir.1));
        // Coordinate along the direction of travel, and the line's fixed coordinate.
        let (s, c, d) = if self.dir.0 != 0 { (self.pos.0, self.pos.1, dx) } else { (self.pos.1, self.pos.0, dy) };
        let q = s / sp;
        let next_k = if d > 0.0 { q.floor() + 1.0 } else { q.ceil() - 1.0 };
        let target = next_k * sp;
        let half = g.half_chord(c);
        let (target, is_int) =
            if target.abs() <= half && g.inside(target, c) { (target, true) } else { (d * half, false) };
        let dist = (target - s).abs();
        let dt = SimDuration::from_secs_f64(dist / self.speed_mps).max(SimDuration(1));
        self.next_t = self.t0 + dt;
        self.next_pos = if self.dir.0 != 0 { (target, c) } else { (c, target) };
        self.next_is_intersection = is_int;
    }

    /// Process the turn or reflection due at `next_event()`; returns the new kinematics.
    pub fn advance(&mut self, p: &ManhattanParams) -> Kinematics {
        self.t0 = self.next_t;
        self.pos = self.next_pos;
        let d = self.dir;
        if self.next_is_intersection {
            let straight = d;
            let left = (-d.1, d.0);
            let right = (d.1, -d.0);
            let options = [straight, left, right];
            let g = &p.grid;
            let stays = |o: (i8, i8)| {
                g.inside(self.pos.0 + f64::from(o.0) * g.spacing_m, self.pos.1 + f64::from(o.1) * g.spacing_m)
            };
            let u: f64 = self.rng.random();
            self.dir = match p.boundary {
                BoundaryRule::Reflect => {
                    let pick = pick_index(&p.p_turn, u);
                    if stays(options[pick]) {
                        options[pick]
                    } else {
                        (-d.0, -d.1)
                    }
                }
                BoundaryRule::Redraw => {
                    let w: Vec<f64> = (0..3).map(|i| if stays(options[i]) { p.p_turn[i] } else { 0.0 }).collect();
                    if w.iter().sum::<f64>() > 0.0 {
                        options[pick_index(&w, u)]
                    } else {
                        (-d.0, -d.1)
                    }
                }
            };
            if p.redraw_speed {
                self.speed_mps = self.rng.random_range(p.speed_min_mps..=p.speed_max_mps);
            }
        } else {
            self.dir = (-d.0, -d.1);
        }
        self.plan(p);
        self.kinematics()
    }
}

fn pick_index(w: &[f64], u: f64) -> usize {
    let total: f64 = w.iter().sum();
    let mut acc = 0.0;
    for (i, &wi) in w.iter().enumerate() {
        acc += wi / total;
        if u < acc && wi > 0.0 {
            return i;
        }
    }
    w.iter().rposition(|&x| x > 0.0).unwrap_or(0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::{node_rng, Stream};

    fn params(r: f64) -> ManhattanParams {
        ManhattanParams::new(Grid { radius_m: r, spacing_m: 60.0 }, &VehicleConfig::default())
    }

    #[test]
    fn rsu_sites_are_nearest_intersections() {
        let g = Grid { radius_m: 250.0, spacing_m: 60.0 };
        let s = g.default_rsu_sites();
        assert_eq!(s[0], (120.0, 120.0));
        assert_eq!(s[2], (-120.0, -120.0));
        let g = Grid { radius_m: 1000.0, spacing_m: 60.0 };
        assert_eq!(g.default_rsu_sites()[0], (480.0, 480.0));
    }

    #[test]
    fn grid_length() {
        let g = Grid { radius_m: 250.0, spacing_m: 60.0 };
        assert_eq!(g.line_indices(), -4..=4);
        let l = g.total_length_m();
        assert!(l > 3000.0 && l < 4000.0 * std::f64::consts::PI, "{l}");
    }

    #[test]
    fn moves_between_intersections() {
        let p = params(250.0);
        let mut m = Manhattan::place(&p, node_rng(3, Stream::Mobility, 0));
        let mut last = m.kinematics();
        for _ in 0..200 {
            let t = m.next_event();
            let (x, y) = last.position_at(t);
            let k = m.advance(&p);
            assert!((x - k.x_m).abs() < 1e-6 && (y - k.y_m).abs() < 1e-6, "continuous path");
            assert!(p.grid.on_street(k.x_m, k.y_m));
            assert!(k.t > last.t);
            last = k;
        }
    }
}
