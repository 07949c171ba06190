// A small typed program against the package's declarations; `npm run
// typecheck` (tsc --noEmit) checks it, including that wrong calls are
// rejected (the @ts-expect-error lines). It is compiled, never run.
import init, {
  analyze,
  convertTable,
  curvesCsv,
  derivativeCurves,
  importFrame,
  importModes,
  mechanismCsv,
  parseShapes,
  parseTable,
  PkflutterError,
  summaryCsv,
  scanlanCriterion,
  sensitivity,
  sensitivityCsv,
  solveFor,
  theodorsenTable,
  uncertaintyFosm,
  uncertaintyHistogramCsv,
  uncertaintySamples,
  uncertaintySamplesCsv,
  uncertaintySummary,
  validate,
  version,
  type AnalysisResult,
  type Solved,
  type FosmEstimate,
  type InputSensitivity,
  type MonteCarloSummary,
  type UncertaintySample,
  type Case,
  type DerivativeCurves,
  type DerivativeTable,
  type EnergyTerm,
  type ErrorCode,
  type ImportedFrame,
  type ImportedModes,
  type Onset,
  type ParsedShapes,
  type ParsedTable,
  type Participation,
  type Problem,
  type Scanlan,
} from "pkflutter/web";
import * as nodeBuild from "pkflutter/node";
import { createPool, PkflutterError as PoolError, type Pool } from "pkflutter/worker";

const flatPlate: Case = {
  name: "Flat plate section",
  deck_width: 31.0,
  derivatives: { plate: { theodorsen: {} } },
  structure: {
    section: {
      mass: 22740,
      inertia: 2470000,
      derivatives: "plate",
      modes: [
        { name: "heave", dof: "heave", frequency_hz: 0.1, damping_ratio: 0.005 },
        { name: "torsion", dof: "torsion", frequency_hz: 0.278, damping_ratio: 0.005 },
      ],
    },
  },
  wind: { u_min: 1, u_max: 80, u_step: 0.5, unit: "m/s" },
};

const measured: Case = {
  deck_width: 31.0,
  derivative_convention: "namini1992",
  derivatives: {
    deck: { table: { reduced_velocity: [2, 4, 8], H1: [-0.5, -1.1, -2.5], A2: [-0.04, -0.09, -0.3] } },
    edge: { quasi_steady: { cl: 0, cd: 0.1, cm: 0, dcl_dalpha: 5, dcd_dalpha: 0, dcm_dalpha: 1.2 } },
  },
  structure: {
    modal: {
      stations: [0, 100, 200],
      segments: [
        { from: 0, to: 100, derivatives: "edge" },
        { from: 100, to: 200, derivatives: "deck", width: 30 },
      ],
      mass_per_length: 15000,
      inertia_per_length: [1.6e6, 1.7e6, 1.6e6],
      modes: [{ name: "T1", frequency_hz: 0.3, damping_ratio: 0.005, torsion: [0, 1, 0] }],
    },
  },
  incidence: [{ angle_deg: 0, derivatives: "deck" }],
  stages: [{ name: "cantilever", structure: flatPlate.structure }],
  design_speed: 250,
  wind: { u_min: 5, u_max: 300, u_step: 5, unit: "km/h" },
  method: "eigen",
};

export async function flutterSpeeds(): Promise<string[]> {
  await init(); // in a browser: fetches pkflutter_bg.wasm next to the module
  const lines: string[] = [`pkflutter ${version()}`];

  const result: AnalysisResult = analyze(flatPlate);
  if (result.flutter) {
    const { velocity_m_s, velocity_km_h, mode, kind } = result.flutter;
    lines.push(`${mode}: ${velocity_m_s.toFixed(1)} m/s (${velocity_km_h.toFixed(0)} km/h), ${kind}`);
  }
  const g = result.governing;
  const verdict: "passes" | "fails" | "no_design_speed" | "no_flutter_in_range" | "below_range" = g.verdict;
  lines.push(`verdict ${verdict}, governing ${g.velocity_m_s ?? "none"} m/s at ${g.angle_deg ?? "main"}°`);
  for (const m of result.modes) lines.push(`${m.name}: ${m.curve.delta.length} points`);
  const onsets: (Onset | null)[] = result.modes.map((m) => m.onset);
  lines.push(onsets.map((o) => o?.velocity_km_h ?? "stable").join(", "));
  for (const w of result.warnings) lines.push(`${w.code}: ${w.message} ${w.path ?? ""}`);
  const [uMin, uMax] = result.wind_m_s;
  lines.push(`swept ${uMin}..${uMax} m/s`);
  result.profile?.forEach((p) => lines.push(`${p.angle_deg}°: ${p.flutter?.velocity_m_s ?? "none"} ${p.margin ?? ""}`));
  result.stages?.forEach((s) => lines.push(`${s.name}: ${s.flutter?.velocity_m_s}`));

  const problems: Problem[] = validate(measured);
  problems.forEach((p) => lines.push(`${p.code} at ${p.path}: ${p.message}`));
  const fromText: AnalysisResult = analyze(JSON.stringify(measured));
  lines.push(String(fromText.margin));

  try {
    analyze({ ...flatPlate, wind: { u_min: 80, u_max: 1, u_step: 1 } });
  } catch (e) {
    if (!(e instanceof PkflutterError)) throw e;
    const code: ErrorCode = e.code;
    const name: "PkflutterError" = e.name;
    lines.push(`${name} ${code} at ${e.path}: ${e.message} (${e.problems.length} problems)`);
  }

  const curves: DerivativeCurves = derivativeCurves(measured, { set: "deck", points: 50 });
  for (const s of curves.sets) {
    lines.push(`${s.set} (${s.kind}): ${s.derivatives.map((d) => `${d.name} ${d.values.length}`).join(", ")}`);
    if (s.table_range) lines.push(`table ${s.table_range[0]}..${s.table_range[1]}`);
  }
  lines.push(String(curves.reached?.[1]));
  derivativeCurves(flatPlate, { reduced_velocities: new Float64Array([2, 4, 8]) });
  const csv: string = curvesCsv(result) + summaryCsv(JSON.stringify(result));
  lines.push(csv.split("\n")[0] ?? "");
  if (result.flutter) {
    const top: EnergyTerm | undefined = result.flutter.energy.terms[0];
    const share: number | null = top ? top.share : null;
    const phases: number[] = result.flutter.participation.map((p: Participation) => p.phase_deg);
    lines.push(`${top?.derivative} ${share} ${phases} ${result.flutter.deck_motion.torsion.edge_amplitude_m.length}`);
    lines.push(mechanismCsv(result).split("\n")[0] ?? "");
  }
  const sensResult = sensitivity(flatPlate);
  const sens = sensResult.sensitivity;
  if (sens) {
    const top: InputSensitivity | undefined = sens.inputs[0];
    lines.push(`${top?.path} ${top?.elasticity} ${sens.curves[0]?.derivative}`);
  }
  lines.push(sensitivityCsv(sensResult).split("\n")[0] ?? "");
  // @ts-expect-error the sensitivity CSV needs a result of sensitivity(), not analyze()
  sensitivityCsv(result);
  const shapes: ParsedShapes = parseShapes("x\tT1 torsion\n0\t0\n100\t1\n200\t0\n", { decimalComma: false });
  lines.push(`${shapes.stations.length} stations, ${shapes.modes.map((m) => m.name)}`);
  const imported: ImportedFrame = importFrame(JSON.stringify({ nodes: [], members: [], modes: [] }));
  lines.push(`${imported.frame.nodes.length} nodes`);
  const fe: ImportedModes = importModes(
    {
      nodes: "node x y z\n1 0 0 0\n2 10 0 0\n",
      shapes: "node mode uy uz rx\n1 1 0 1 0\n2 1 0 1 0\n",
      modes: "mode frequency_hz\n1 0.2\n",
    },
    { format: "table", axes: { span: "+x", wind: "+y", up: "+z" }, damping_ratio: 0.005, mass_normalized: true },
  );
  lines.push(`${fe.modal.stations.length} stations, ${fe.report.modes.length} modes, ${fe.report.axes}`);
  const solved: Solved = solveFor(JSON.stringify({}), "/deck_width", { margin: 1.1 });
  lines.push(`${solved.parameter} = ${solved.value}, ${solved.notes.length} notes`);
  // @ts-expect-error a target is {margin} or {targetSpeed}, not a number
  solveFor("{}", "/deck_width", 1.1);
  // @ts-expect-error an axis is a signed global axis, not a word
  importModes({}, { format: "table", axes: { span: "along", wind: "+y", up: "+z" }, damping_ratio: 0.005 });

  const plate: DerivativeTable = theodorsenTable([2, 4, 8], "simiu-scanlan");
  const { H4: _h4, A4: _a4, ...nine } = plate;
  const paper: DerivativeTable = convertTable(nine, "simiu-scanlan", "namini1992");
  lines.push(`A2* at U/NB = 8: ${paper.A2?.[2]}`);
  const parsed: ParsedTable = parseTable("U/NB\tH1*\tA2*\n2\t-0.5\t-0.04\n4\t-1.1\t-0.09\n", { decimalComma: null });
  lines.push(
    `delimiter ${JSON.stringify(parsed.delimiter)}, decimal comma ${parsed.decimalComma}, ${parsed.warnings.length} warnings`,
  );
  const fromCsv: ParsedTable = parseTable("U/NB,H1\n2,-0.5\n4,-1.1\n"); // options may be left out
  lines.push(fromCsv.delimiter);
  const kTable: ParsedTable = parseTable("K\th1\n1.2\t-0.5\n0.4\t-1.6\n", { form: "polimi" });
  const abscissa: "reduced_velocity" | "reduced_velocity_omega" | "reduced_frequency" = kTable.abscissa;
  lines.push(abscissa);
  const pasted: Case = {
    ...flatPlate,
    derivative_convention: "simiu-scanlan",
    derivatives: { plate: { table: parsed.table } },
  };
  const scanlan: (Scanlan | null)[] = scanlanCriterion(pasted);
  lines.push(scanlan.map((s) => s?.velocity_m_s ?? "-").join(", "));

  // A Monte Carlo run in two chunks, summarized as analyze would.
  const uncertain: Case = { ...flatPlate, uncertainty: { samples: 20, per_derivative: { A2: 0.25 } } };
  const chunks: UncertaintySample[] = [
    ...uncertaintySamples(uncertain, 0, 10).samples,
    ...uncertaintySamples(uncertain, 10, 10).samples,
  ];
  const mc: MonteCarloSummary = uncertaintySummary(uncertain, chunks);
  lines.push(`${mc.mean_m_s} ${mc.quantiles.p95} ${analyze(uncertain).uncertainty?.monte_carlo.p_below_design}`);
  const first: FosmEstimate = uncertaintyFosm(uncertain);
  lines.push(`${first.flutter_velocity_m_s} ${first.design_speed_m_s} ${first.fosm?.std_m_s}`);
  lines.push(uncertaintySamplesCsv(chunks) + uncertaintyHistogramCsv(mc));
  // @ts-expect-error the histogram CSV is of a summary, not of samples
  uncertaintyHistogramCsv(chunks);

  // The Node build has the same functions and types, without init.
  const sameResult: AnalysisResult = nodeBuild.analyze(flatPlate);
  lines.push(String(sameResult.flutter?.frequency_hz));
  return lines;
}

export async function inWorkers(signal: AbortSignal): Promise<number[]> {
  const pool: Pool = createPool({ size: 2 });
  try {
    const results: AnalysisResult[] = await Promise.all([flatPlate, measured].map((c) => pool.analyze(c, { signal })));
    const problems: Problem[] = await pool.call("validate", [measured]);
    const table: DerivativeTable = await pool.call("theodorsenTable", [[2, 4], "namini1992"], { signal });
    const text: string = await pool.call("curvesCsv", [results[0]!]);
    void text;
    return [
      pool.size,
      problems.length,
      table.reduced_velocity.length,
      ...results.map((r) => r.flutter?.velocity_m_s ?? 0),
    ];
  } catch (e) {
    if (e instanceof PoolError) return [e.problems.length];
    throw e;
  } finally {
    pool.terminate();
  }
}

export function rejectedAtCompileTime(): void {
  // @ts-expect-error deck_width must be a number in m
  analyze({ ...flatPlate, deck_width: "31 m" });
  // @ts-expect-error structure needs section, modal or frame
  validate({ ...flatPlate, structure: { beam: {} } });
  // @ts-expect-error the convention is namini1992 or simiu-scanlan
  theodorsenTable([2, 4], "scanlan");
  const mode: Case["structure"] = {
    // @ts-expect-error dof is heave, sway or torsion
    section: { mass: 1, inertia: 1, derivatives: "x", modes: [{ dof: "twist", frequency_hz: 1, damping_ratio: 0 }] },
  };
  void mode;
  // @ts-expect-error parseTable takes text
  parseTable(42);
  // @ts-expect-error the option is decimalComma
  parseTable("U/NB,H1", { decimal_comma: true });
  // @ts-expect-error the form is one of scanlan, namini1992, polimi
  parseTable("K,H1", { form: "simiu-scanlan" });
  // @ts-expect-error curvesCsv takes a result document, not a case
  curvesCsv(flatPlate);
  const pool = createPool();
  // @ts-expect-error no such function
  void pool.call("analyse", [flatPlate]);
  // @ts-expect-error theodorsenTable takes reduced velocities and a convention
  void pool.call("theodorsenTable", [[2, 4]]);
  // @ts-expect-error samples is a number
  analyze({ ...flatPlate, uncertainty: { samples: "1000" } });
  // @ts-expect-error uncertaintySamples takes start and count
  uncertaintySamples(flatPlate, 0);
  // @ts-expect-error the option is size
  createPool({ workers: 2 });
}
