// The large frame (20 000 members and 24 modes; BENCHMARKS.md, "Large
// model"), generated here rather than committed: the JavaScript twin of
// benches/support/cases.rs `frame(n_modes, n_members, n_speeds)`, which
// `cargo bench --bench flutter -- --large` runs natively. A cambered deck
// spine of `members` members over a 1000 m span (y = 8 sin(πx/L)), modes in
// three half-sine families (heave −uy, torsion rx, sway uz), the outer 15 %
// at each end on the "ends" set and a 33 m width. The derivative tables are
// the flat plate's (the package's theodorsenTable, simiu-scanlan) with the
// benchmark's illustrative sway and cross terms. Illustrative numbers.

const MASS = 22740;
const INERTIA = 2.47e6;
const SPAN = 1000;

/** @param {(v: number[], c: string) => any} theodorsenTable the package's @param {number} scale */
function table(theodorsenTable, scale) {
  const vr = Array.from({ length: 24 }, (_, i) => 0.5 + i);
  const t = theodorsenTable(vr, "simiu-scanlan");
  /** @type {Record<string, number[]>} */
  const out = { reduced_velocity: vr };
  for (const name of ["H1", "H2", "H3", "H4", "A1", "A2", "A3", "A4"])
    out[name] = Array.isArray(t[name]) ? t[name].map((/** @type {number} */ x) => scale * x) : vr.map(() => 0);
  /** @param {(v: number) => number} f */
  const col = (f) => vr.map((v) => scale * f(v));
  out.P1 = col((v) => -0.12 * v);
  out.P2 = col((v) => 0.01 * v);
  out.P3 = col((v) => 0.004 * v * v);
  out.P4 = col((v) => 0.01 * v);
  out.P5 = col((v) => -0.02 * v);
  out.P6 = col((v) => 0.002 * v);
  out.H5 = col((v) => 0.05 * v);
  out.H6 = col((v) => 0.01 * v);
  out.A5 = col((v) => -0.01 * v);
  out.A6 = col((v) => 0.002 * v);
  return out;
}

/** @param {number} n */
function modeList(n) {
  const out = [];
  for (let k = 1; out.length < n; k++) {
    out.push({ name: `V${k}`, f: 0.1 * k ** 1.2, mg: 0.5 * MASS * SPAN, dof: 0, k });
    out.push({ name: `T${k}`, f: 0.278 * k ** 1.1, mg: 0.5 * INERTIA * SPAN, dof: 2, k });
    out.push({ name: `L${k}`, f: 0.06 * k ** 1.3, mg: 0.5 * MASS * SPAN, dof: 1, k });
  }
  return out.slice(0, n);
}

/**
 * The case object.
 * @param {{theodorsenTable: (v: number[], c: string) => any}} pk the package (for the flat plate's table)
 * @param {{modes?: number, members?: number, speeds?: number}} [size]
 */
export function largeFrame(pk, { modes = 24, members = 20000, speeds = 400 } = {}) {
  const x = Array.from({ length: members + 1 }, (_, i) => (SPAN * i) / members);
  const nodes = x.map((xi, i) => ({ id: i, x: xi, y: 8 * Math.sin((Math.PI * xi) / SPAN), z: 0 }));
  const list = [];
  for (let k = 0; k < members; k++) {
    const xm = 0.5 * (x[k] + x[k + 1]);
    list.push(
      xm < 0.15 * SPAN || xm > 0.85 * SPAN ? { i: k, j: k + 1, derivatives: "ends", width: 33 } : { i: k, j: k + 1 },
    );
  }
  const step = Math.round((120 / (speeds - 1)) * 1e6) / 1e6;
  return {
    name: `large frame: ${modes} modes, ${members} members, ${speeds} speeds (generated, illustrative)`,
    air_density: 1.225,
    deck_width: 31,
    derivative_convention: "simiu-scanlan",
    derivatives: { main: { table: table(pk.theodorsenTable, 1) }, ends: { table: table(pk.theodorsenTable, 1.15) } },
    structure: {
      frame: {
        derivatives: "main",
        nodes,
        members: list,
        modes: modeList(modes).map((m) => ({
          name: m.name,
          frequency_hz: m.f,
          damping_ratio: 0.005,
          generalized_mass: m.mg,
          shape: x.map((xi) => {
            const s = Math.sin((m.k * Math.PI * xi) / SPAN);
            const r = [0, 0, 0, 0, 0, 0];
            if (m.dof === 0) r[1] = -s;
            else if (m.dof === 1) r[2] = s;
            else r[3] = s;
            return r;
          }),
        })),
      },
    },
    wind: { u_min: 2, u_max: 2 + step * (speeds - 1), u_step: step },
  };
}
