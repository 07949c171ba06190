// The package's TypeScript declarations (hand-written; the data types follow
// docs/case-format.md, docs/results.md and schema/*.json). The entries'
// declarations (web.d.mts, node.d.mts, node.d.cts, worker.d.mts) re-export
// these. `npm run typecheck` checks them with js/typed-usage.ts.
/** The two named conventions (docs/case-format.md, "The conventions"):
 * `"namini1992"`: forces referenced to ½ρU²(2B), the paper's nine derivatives
 * H1-H3, P1-P3, A1-A3; `"simiu-scanlan"`: ½ρU²B, all eighteen; both in
 * pkflutter's directions (heave down, sway downwind, twist nose-up). */
export type Convention = "namini1992" | "simiu-scanlan";

/** The form of a table's columns: `scanlan` (H1…A6 on ½ρU²B), `namini1992`
 * (the paper's nine on ½ρU²(2B)) or `polimi` (Zasso's h1…h6, a1…a6, p1…p6,
 * held constant beyond the table; docs/method.md §1). */
export type TableForm = "scanlan" | "namini1992" | "polimi";

/** A convention as an object: the form and the directions of the lab's
 * axes; an absent direction is pkflutter's (down, downwind, nose-up). */
export interface ConventionObject {
  form: TableForm;
  /** Direction of positive heave h and lift L; default "down". */
  heave?: "down" | "up";
  /** Direction of positive sway p and drag D; default "downwind". */
  sway?: "downwind" | "upwind";
  /** Direction of positive twist α and moment M; default "nose-up". */
  twist?: "nose-up" | "nose-down";
}

/** `derivative_convention`: a name (`"simiu-scanlan"` = `{form:
 * "scanlan"}`, `"namini1992"` = `{form: "namini1992"}`) or an object. */
export type TableConvention = Convention | ConventionObject;

/** The directions of a set's values, every one spelt out. */
export interface Directions {
  heave: "down" | "up";
  sway: "downwind" | "upwind";
  twist: "nose-up" | "nose-down";
}

/** A convention as results report it: the name when it is one of the two
 * names', else the object with every field. */
export type ReportedConvention = Convention | (Directions & { form: TableForm });

/** The eighteen flutter-derivative names (without the star). */
export type DerivativeName =
  | "H1"
  | "H2"
  | "H3"
  | "H4"
  | "H5"
  | "H6"
  | "P1"
  | "P2"
  | "P3"
  | "P4"
  | "P5"
  | "P6"
  | "A1"
  | "A2"
  | "A3"
  | "A4"
  | "A5"
  | "A6";

/** The eighteen Polimi coefficient names (form `polimi`). */
export type PolimiName =
  | "h1"
  | "h2"
  | "h3"
  | "h4"
  | "h5"
  | "h6"
  | "a1"
  | "a2"
  | "a3"
  | "a4"
  | "a5"
  | "a6"
  | "p1"
  | "p2"
  | "p3"
  | "p4"
  | "p5"
  | "p6";

/** A table of flutter derivatives against reduced velocity U/(NB), strictly
 * increasing; each derivative column has one value per row (what
 * `parseTable` and `theodorsenTable` return). */
export type DerivativeTable = {
  reduced_velocity: number[];
  /** Where the values come from (free text, ignored by the computation). */
  source?: string;
} & { [D in DerivativeName]?: number[] };

/** A case-format table as a lab sends it: exactly one abscissa
 * (`reduced_velocity` U/(NB), `reduced_velocity_omega` U/(ωB) = 1/K or
 * `reduced_frequency` K = Bω/U), rows strictly rising or strictly falling,
 * columns of the convention's form (H1…A6, or h1…p6 for `polimi`). */
export type CaseTable = (
  | { reduced_velocity: number[]; reduced_velocity_omega?: never; reduced_frequency?: never }
  | { reduced_velocity_omega: number[]; reduced_velocity?: never; reduced_frequency?: never }
  | { reduced_frequency: number[]; reduced_velocity?: never; reduced_velocity_omega?: never }
) & {
  source?: string;
} & { [D in DerivativeName | PolimiName]?: number[] };

/** Quasi-steady derivatives from static coefficients (referenced to B, B²). */
export interface QuasiSteady {
  cl: number;
  cd: number;
  cm: number;
  /** Slopes per radian. */
  dcl_dalpha: number;
  dcd_dalpha: number;
  dcm_dalpha: number;
  /** Rotation lag as a fraction of B (default 0). */
  rotation_lag?: number;
}

/** One derivative set: exactly one of `table`, `theodorsen`, `quasi_steady`. */
export type DerivativeSet =
  { table: CaseTable } | { theodorsen: Record<string, never> } | { quasi_steady: QuasiSteady };

/** Name, natural frequency and mechanical damping of a mode. */
export interface ModeHeader {
  /** Default `"mode N"`. Names must be unique within a structure. */
  name?: string;
  frequency_hz: number;
  /** Fraction of critical, e.g. 0.005 for 0.5 %. */
  damping_ratio: number;
}

export interface SectionMode extends ModeHeader {
  dof: "heave" | "sway" | "torsion";
}

/** A section model per unit span. */
export interface SectionModel {
  /** kg/m */
  mass: number;
  /** Mass moment of inertia, kg·m²/m. */
  inertia: number;
  /** Name of a set in `Case.derivatives`. */
  derivatives: string;
  modes: SectionMode[];
}

/** A portion of the deck with its own derivative set (modal model). */
export interface ModalSegment {
  /** Station x in m. */
  from: number;
  to: number;
  derivatives: string;
  /** Deck width in m (default: the model's width). */
  width?: number;
}

/** A mode of a modal model: shape values at the stations. */
export interface ModalMode extends ModeHeader {
  /** Required unless the model gives mass_per_length and inertia_per_length. */
  generalized_mass?: number;
  /** Heave shape in m (downward), one value per station. */
  heave?: number[];
  /** Sway shape in m (downwind). */
  sway?: number[];
  /** Twist in rad (nose-up). */
  torsion?: number[];
}

/** Stations along the deck with mode shapes there. Give exactly one of
 * `derivatives` and `segments`. */
export interface ModalModel {
  /** x in m, strictly increasing, at least 2. */
  stations: number[];
  derivatives?: string;
  segments?: ModalSegment[];
  /** Deck width in m (default: Case.deck_width). */
  width?: number;
  /** kg/m: one number, or one per station. */
  mass_per_length?: number | number[];
  /** kg·m²/m: one number, or one per station. */
  inertia_per_length?: number | number[];
  modes: ModalMode[];
}

export interface FrameNode {
  /** Default: the index in `nodes`. */
  id?: number | string;
  /** Global coordinates in m: x along the span, y up, z lateral downwind. */
  x: number;
  y: number;
  z: number;
}

export interface FrameMember {
  id?: number | string;
  /** Node ids of the two ends. */
  i: number | string;
  j: number | string;
  /** Deck width in m (default: Case.deck_width). */
  width?: number;
  /** Default: the frame's `derivatives`. */
  derivatives?: string;
}

export interface FrameMode extends ModeHeader {
  /** Φᵀ M Φ */
  generalized_mass: number;
  /** One [ux, uy, uz (m), rx, ry, rz (rad)] per node, in the order of nodes. */
  shape: number[][];
}

/** The paper's space-frame deck (Namini et al. 1992, Fig. 1). */
export interface FrameModel {
  nodes: FrameNode[];
  members: FrameMember[];
  derivatives?: string;
  modes: FrameMode[];
}

/** A single-span suspension bridge by its parameters (SI units; ranges in
 * docs/case-format.md); its modes are computed (bridgeModes). */
export interface SuspensionBridge {
  /** Span L between the towers, m. */
  span: number;
  /** Cable sag at mid-span, m (0.001 to 0.25 of the span). */
  sag: number;
  /** Hanger length at mid-span, m (required for lateral modes). */
  hanger_length_mid?: number;
  /** Distance between the two cables, m (required for torsional modes). */
  cable_spacing?: number;
  /** Each cable: area m², modulus Pa, mass per length kg/m. */
  cable: { area: number; modulus: number; mass_per_length: number };
  /** Deck: kg/m, kg·m²/m, N·m², N·m², N·m², N·m⁴. */
  deck: {
    mass_per_length: number;
    inertia_per_length?: number;
    ei_vertical?: number;
    ei_lateral?: number;
    gj?: number;
    ei_warping?: number;
  };
  /** Modes kept per family (whole numbers, default 0, 1 to 48 in all). */
  modes: { vertical?: number; torsional?: number; lateral?: number };
  damping_ratio: number;
  /** Finite elements along the span, 8 to 400 (default 100). */
  elements?: number;
  derivatives: string;
  /** m/s², default 9.81. */
  gravity?: number;
}

/** Exactly one of `section`, `modal`, `frame`, `suspension_bridge`. */
export type Structure =
  { section: SectionModel } | { modal: ModalModel } | { frame: FrameModel } | { suspension_bridge: SuspensionBridge };

/** A mode computed from a suspension bridge (result `structure_modes`). */
export interface StructureMode {
  /** V1, V2, ..., T1, ..., L1, ... */
  name: string;
  family: "vertical" | "torsional" | "lateral";
  frequency_hz: number;
  generalized_mass: number;
  /** The deck's shape at the stations: one of these, by family. */
  heave?: number[];
  torsion?: number[];
  sway?: number[];
}

/** The result's `structure_modes`. */
export interface StructureModes {
  stations: number[];
  /** Horizontal dead-load tension of one cable, N. */
  cable_tension_n: number;
  /** Irvine's λ² of the cables. */
  irvine_lambda2: number;
  modes: StructureMode[];
}

export interface WindRange {
  u_min: number;
  u_max: number;
  u_step: number;
  /** Default "m/s". */
  unit?: "m/s" | "km/h";
}

export interface Incidence {
  angle_deg: number;
  /** Derivative set at this angle. */
  derivatives: string;
}

export interface Stage {
  name?: string;
  structure: Structure;
}

/** A flutter case (docs/case-format.md, schema/case.schema.json). SI units. */
export interface Case {
  $schema?: string;
  name?: string;
  description?: string;
  /** kg/m³, default 1.25. */
  air_density?: number;
  /** B in m: the reference width of K = Bω/U and of the derivatives. */
  deck_width: number;
  /** Required when any set is a table; never guessed. */
  derivative_convention?: TableConvention;
  /** Named derivative sets, referenced by name from the structure. */
  derivatives: { [name: string]: DerivativeSet };
  structure: Structure;
  wind: WindRange;
  /** Default "pkf" (the paper's determinant iteration). */
  method?: "pkf" | "eigen";
  /**
   * The velocity the self-excited damping acts on (docs/method.md §3).
   * Default "harmonic" (the paper's eqs. 13-14); "complex": that of the
   * decaying motion, the complex root (the IABSE TG3.1 in-wind values).
   * The flutter point is the same in both.
   */
  aerodynamic_damping?: "harmonic" | "complex";
  /** A flutter profile: one analysis per angle of incidence. */
  incidence?: Incidence[];
  /** In the unit of wind.unit. */
  design_speed?: number;
  /** Construction stages analysed with the same sets and wind. */
  stages?: Stage[];
  /** Uncertainty of the inputs: the result then carries `uncertainty`. */
  uncertainty?: UncertaintySpec;
}

/** The case's `uncertainty` block (docs/case-format.md, "Uncertainty"):
 * coefficients of variation (standard deviation / mean) of the inputs,
 * every field optional. */
export interface UncertaintySpec {
  /** Every derivative curve of every table set, and every static
   * coefficient of a quasi-steady set; default 0.1, 0 to 0.3. */
  derivatives_cov?: number;
  /** Every natural frequency; default 0.02, 0 to 0.3. */
  frequency_cov?: number;
  /** Every damping ratio; default 0.3, 0 to 1. */
  damping_cov?: number;
  /** Every generalized mass (a section's mass and inertia); default 0, 0 to 0.3. */
  mass_cov?: number;
  /** Monte Carlo samples; default 1000, 1 to 100 000. */
  samples?: number;
  /** Default 1; a whole number from 0 to 2^53. */
  seed?: number;
  /** CoV overrides of single curves (`"A2": 0.25`) or quasi-steady coefficients (`"dcm_dalpha": 0.2`). */
  per_derivative?: { [name: string]: number };
}

/** The flutter point: the lowest speed where some mode's δ crosses zero. */
export interface Flutter {
  velocity_m_s: number;
  velocity_km_h: number;
  frequency_hz: number;
  /** U/(NB) at flutter, N the flutter frequency. */
  reduced_velocity: number;
  /** K = Bω/U at flutter. */
  reduced_frequency: number;
  /** Name of the critical mode. */
  mode: string;
  kind: "damping-driven" | "stiffness-driven";
  /** Each mode's part in the flutter eigenvector v (largest 1, phase 0), in mode order. */
  participation: Participation[];
  /** Work per cycle by each derivative term and by the structural damping. */
  energy: FlutterEnergy;
  /** Kinetic-energy shares of heave, sway and twist (sum 1). */
  dof_share: DofShare;
  /** The flutter motion q̂(x) = Φ(x) v along the deck. */
  deck_motion: DeckMotion;
}

/** One mode's part in the flutter mode (docs/results.md). */
export interface Participation {
  mode: string;
  /** |v_i|, the largest is 1. */
  amplitude: number;
  /** arg v_i in degrees, (−180, 180]. */
  phase_deg: number;
}

/** Work per cycle (J; per metre for a section model) of the flutter motion. */
export interface FlutterEnergy {
  /** W_s = π ω vᴴ Dg v, dissipated by the mechanical damping. */
  structural_damping: number;
  /** Sorted by |work|, largest first; zero terms left out. Σ work = structural_damping. */
  terms: EnergyTerm[];
}

export interface EnergyTerm {
  /** Derivative set name. */
  set: string;
  /** In the simiu-scanlan form. */
  derivative: DerivativeName;
  /** W_d; positive feeds energy into the motion. */
  work: number;
  /** W_d / W_s; null when W_s = 0. */
  share: number | null;
}

export interface DofShare {
  heave: number;
  sway: number;
  torsion: number;
}

/** Amplitude and phase (degrees) at each x of `DeckMotion`. */
export interface DofMotion {
  amplitude: number[];
  phase_deg: number[];
}

export interface DeckMotion {
  /** Stations or deck nodes along the deck in m; [0] for a section. */
  x: number[];
  /** m, down. */
  heave: DofMotion;
  /** m, downwind. */
  sway: DofMotion;
  /** rad, nose-up; edge_amplitude_m = amplitude × B/2 in m. */
  torsion: DofMotion & { edge_amplitude_m: number[] };
}

/** Pre- and postflutter curves of one mode (paper Figs. 13-16). */
export interface Curve {
  velocity_m_s: number[];
  /** δ = Re p / Im p (the paper's "logarithmic decrement"). */
  delta: number[];
  /** ζ = −δ/√(1+δ²); negative means unstable. */
  damping_ratio: number[];
  frequency_hz: number[];
}

/** Where a mode's δ first crosses zero (its own flutter onset), refined as
 * the flutter point is; the critical mode's onset is the flutter point. */
export interface Onset {
  velocity_m_s: number;
  velocity_km_h: number;
  frequency_hz: number;
}

export interface ModeResult {
  name: string;
  natural_frequency_hz: number;
  mechanical_damping_ratio: number;
  generalized_mass: number;
  curve: Curve;
  /** Null when the mode's δ never goes from negative to ≥ 0 in the range
   * (or is ≥ 0 from the first speed on). */
  onset: Onset | null;
}

/** Scanlan's single-mode criterion for one mode. */
export interface Scanlan {
  mode: string;
  velocity_m_s: number;
  velocity_km_h: number;
  frequency_hz: number;
}

export interface ResultWarning {
  code: string;
  message: string;
  /** JSON pointer to the input it concerns. */
  path?: string;
  velocity_m_s?: number;
  mode?: string;
}

export interface StructureResult {
  flutter: Flutter | null;
  modes: ModeResult[];
  /** One entry per mode; null where the criterion predicts no flutter. */
  scanlan: (Scanlan | null)[];
}

export interface ProfilePoint {
  angle_deg: number;
  derivatives: string;
  flutter: Flutter | null;
  scanlan: (Scanlan | null)[];
  /** Flutter speed / design speed. */
  margin?: number;
}

export interface StageResult extends StructureResult {
  name: string;
}

/** governing.verdict (docs/results.md, "governing"). */
export type Verdict = "passes" | "fails" | "no_design_speed" | "no_flutter_in_range" | "below_range";

/**
 * The verdict over the main structure, every angle of incidence and every
 * stage: the lowest flutter speed against the design speed. Every field is
 * present, null where it does not apply.
 */
export interface Governing {
  verdict: Verdict;
  /** Free of flutter up to the design speed: true, false, or null when the result cannot say. */
  passes: boolean | null;
  /** The governing flutter speed; null without a flutter point. */
  velocity_m_s: number | null;
  velocity_km_h: number | null;
  frequency_hz: number | null;
  /** Its critical mode (below_range: the mode unstable at the lowest speed). */
  mode: string | null;
  /** The governing angle of incidence; null for the main structure and stages. */
  angle_deg: number | null;
  /** The governing stage's name; null otherwise. */
  stage: string | null;
  /** Governing flutter speed / design speed. */
  margin: number | null;
  /** no_flutter_in_range only: every structure is stable up to this speed (m/s). */
  stable_to_m_s: number | null;
  /** no_flutter_in_range with a design speed: stable_to_m_s / design speed, a lower bound of the margin. */
  margin_at_least: number | null;
}

/** The result document: the same JSON as the command-line program. */
export interface AnalysisResult extends StructureResult {
  name?: string;
  method: "pkf" | "eigen";
  aerodynamic_damping: "harmonic" | "complex";
  derivative_convention: ReportedConvention | null;
  air_density: number;
  deck_width: number;
  /** [u_min, u_max, u_step] in m/s. */
  wind_m_s: [number, number, number];
  profile?: ProfilePoint[];
  design_speed_m_s?: number;
  /** Lowest flutter speed (main structure and profile) / design speed. */
  margin?: number;
  /** The verdict: the lowest flutter speed over every structure against the design speed. */
  governing: Governing;
  stages?: StageResult[];
  /** The computed modes, when the structure is a suspension_bridge. */
  structure_modes?: StructureModes;
  /** Present when the case has an `uncertainty` block. */
  uncertainty?: UncertaintyResult;
  warnings: ResultWarning[];
  /** pkflutter version that computed this. */
  version: string;
}

/** One Monte Carlo sample's flutter outcome (uncertaintySamples). */
export type UncertaintySample =
  { outcome: "flutter"; velocity_m_s: number } | { outcome: "no_flutter" | "below_range"; velocity_m_s: null };

/** uncertaintySamples(): samples start .. start + count of a case's run. */
export interface UncertaintySamples {
  start: number;
  count: number;
  seed: number;
  samples: UncertaintySample[];
}

/** A quantile that needs samples whose flutter speed is outside the range:
 * at least (above_u_max) or at most (below_u_min) bound_m_s; both_ends:
 * unbounded (bound_m_s null). */
export interface CensoredQuantile {
  side: "above_u_max" | "below_u_min" | "both_ends";
  bound_m_s: number | null;
}

/** The Monte Carlo summary (docs/results.md, "Uncertainty"). Mean, std and
 * histogram are over the samples that flutter in the wind range. */
export interface MonteCarloSummary {
  samples: number;
  seed: number;
  /** Samples that flutter within the range: mean, std and histogram are of these. */
  fluttered: number;
  mean_m_s: number | null;
  std_m_s: number | null;
  /** Over every sample ranked; null where the quantile falls on a sample
   * whose speed lies outside the range. */
  quantiles: { p05: number | null; p50: number | null; p95: number | null };
  /** For each null quantile: beyond which end of the range, and its bound. */
  quantiles_censored: { p05: CensoredQuantile | null; p50: CensoredQuantile | null; p95: CensoredQuantile | null };
  /** counts[i] speeds in [edges[i], edges[i+1]) (the last bin closed). */
  histogram: { edges: number[]; counts: number[] };
  /** Samples without flutter up to wind.u_max. */
  no_flutter: number;
  /** Samples already unstable at wind.u_min. */
  below_range: number;
  /** Fraction of samples with U_f below the design speed; null when the
   * case has none or it cannot be told. */
  p_below_design: number | null;
}

/** First-order second-moment estimate of the flutter speed from the exact
 * sensitivities (docs/results.md, "uncertainty"), m/s. */
export interface Fosm {
  mean_m_s: number;
  std_m_s: number;
}

/** The result's `uncertainty`. */
export interface UncertaintyResult {
  /** Null without a flutter point in the range, or where the sensitivities
   * are not defined (a stability boundary tangent to the speed axis). */
  fosm: Fosm | null;
  monte_carlo: MonteCarloSummary;
}

/** uncertaintyFosm(): what analyze gives as `flutter.velocity_m_s`,
 * `design_speed_m_s` and `uncertainty.fosm`, each null where it has none. */
export interface FosmEstimate {
  flutter_velocity_m_s: number | null;
  design_speed_m_s: number | null;
  fosm: Fosm | null;
}

/** The derivative of the flutter speed and frequency with respect to one
 * input of the case (sensitivity(); docs/results.md). */
export interface InputSensitivity {
  /** JSON pointer of the input in the case, e.g. "/derivatives/deck/table/A2/3". */
  path: string;
  /** The input's value, as written in the case (or its default). */
  value: number;
  /** dU_f/dθ in m/s per unit of the input. */
  d_velocity: number;
  /** Flutter frequency's derivative in Hz per unit of the input. */
  d_frequency: number;
  /** value / U_f · dU_f/dθ: the relative change of U_f per relative change of the input. */
  elasticity: number;
}

/** One derivative curve of one set scaled by 1 + ε along its whole length. */
export interface CurveSensitivity {
  set: string;
  /** "H1" … "A6" (the case's convention and simiu-scanlan name them alike). */
  derivative: string;
  /** dU_f/dε in m/s (a 10 % error moves U_f by about 0.1·d_velocity). */
  d_velocity: number;
  /** (1/U_f)·dU_f/dε. */
  elasticity: number;
}

/** Exact sensitivities at the flutter point, each list sorted by |elasticity|. */
export interface Sensitivity {
  inputs: InputSensitivity[];
  curves: CurveSensitivity[];
}

/** sensitivity(): the result document with its sensitivities; null (and a
 * warning "sensitivity_unavailable") when there is no flutter point. */
export interface SensitivityResult extends AnalysisResult {
  sensitivity: Sensitivity | null;
}

/** Machine-readable class of a problem (`error.code`). */
export type ErrorCode =
  | "invalid_json"
  | "invalid_input"
  | "missing_field"
  | "unknown_field"
  | "unknown_reference"
  | "too_large"
  | "no_convergence"
  | "invalid_table";

/** One problem with an input or a computation. */
export interface Problem {
  code: ErrorCode;
  /** JSON pointer (RFC 6901) to the offending field; "" for the whole argument. */
  path: string;
  /** A sentence a user can act on. */
  message: string;
}

/** What every function of this package throws for a bad input or a failed
 * computation. `message` is `"CODE at PATH: message"` of the first problem,
 * with `" (and N more problems, see error.problems)"` when there are more. */
export declare class PkflutterError extends Error {
  constructor(problems: Problem[], options?: { cause?: unknown });
  name: "PkflutterError";
  /** Code of the first problem. */
  code: ErrorCode;
  /** Path of the first problem. */
  path: string;
  /** All problems, the most relevant first. */
  problems: Problem[];
}

/** Options of the text readers (parseTable, parseShapes). */
export interface ParseTableOptions {
  /** true: numbers use a decimal comma (0,25); false: a decimal point;
   * absent or null: detected from the cells. */
  decimalComma?: boolean | null;
  /** parseTable only: the form of the derivatives, which names the columns:
   * "scanlan" (absent or null) and "namini1992" give H1..A6, "polimi"
   * gives h1..a6. */
  form?: "scanlan" | "namini1992" | "polimi" | null;
}

/** The abscissa key of a derivative table: U/(NB) (N in Hz), U/(ωB) = 1/K
 * (ω in rad/s) or K = Bω/U (B the full deck width). */
export type TableAbscissa = "reduced_velocity" | "reduced_velocity_omega" | "reduced_frequency";

/** A derivative table read from text. */
export interface ParsedTable {
  /** Ready for `{ table }` in a derivative set, its rows in the order of the
   * text (rising or falling); the text says nothing of the convention, so
   * the case must state `derivative_convention`. */
  table: DerivativeTable;
  /** Which key of `table` holds the abscissa. */
  abscissa: TableAbscissa;
  /** The column delimiter found: "\t", ";", "," or " " (runs of spaces). */
  delimiter: "\t" | ";" | "," | " ";
  /** Whether numbers were read with a decimal comma. */
  decimalComma: boolean;
  /** Things worth knowing that did not prevent reading. */
  warnings: string[];
}

export type ParseShapesOptions = Pick<ParseTableOptions, "decimalComma">;

/** Mode shapes read from text (parseShapes): one row per station, a column
 * of stations (x in m) and one column per mode and degree of freedom. */
export interface ParsedShapes {
  /** x in m. */
  stations: number[];
  /** One entry per mode named in the header, with its shape columns. */
  modes: Array<Pick<ModalMode, "heave" | "sway" | "torsion"> & { name: string }>;
  delimiter: "\t" | ";" | "," | " ";
  decimalComma: boolean;
  warnings: string[];
}

/** A signed global axis of the FE model. */
export type GlobalAxis = "+x" | "-x" | "+y" | "-y" | "+z" | "-z" | "x" | "y" | "z";

/** The options of importModes (and of `pkflutter --import-modes`;
 * docs/import-modes.md). */
export interface ImportModesOptions {
  /** The export's format. */
  format: "table" | "sap2000" | "wawi";
  /** File names by key (table: nodes, shapes, modes; wawi: modal, element;
   * sap2000: any of tables, coordinates, displacements, frequencies),
   * for messages here (the CLI reads them, relative to the options file). */
  files?: { [key: string]: string };
  /** The deck's directions in the global axes: stations increase along
   * `span`, the wind blows to `wind`, `up` is up; mutually perpendicular and
   * right-handed (span × wind = up). */
  axes: { span: GlobalAxis; wind: GlobalAxis; up: GlobalAxis };
  /** The mechanical damping ratio of every mode (e.g. 0.005). */
  damping_ratio: number;
  /** The deck's node ids; default every node. */
  deck_nodes?: Array<string | number>;
  /** The mode numbers to import; default all (at most 48). */
  modes?: number[];
  /** The shapes are mass-normalized (ΦᵀMΦ = 1 in the export's units). */
  mass_normalized?: boolean;
  /** The export's units; default m and kg. */
  units?: { length?: "m" | "mm" | "ft"; mass?: "kg" | "t" };
  /** Twist from the rotation about the span axis (default), or from the
   * vertical displacements of girder pairs over their spacing. */
  torsion_from?: "rotation" | { girders: Array<[string | number, string | number]> };
  /** A derivative set name to write into the modal block. */
  derivatives?: string;
}

/** What importModes read and did. */
export interface ImportModesReport {
  format: "table" | "sap2000" | "wawi";
  /** One line per file read. */
  read: string[];
  nodes: number;
  deck_nodes: number;
  /** The mode numbers imported, ascending. */
  modes: number[];
  /** The axes and what heave, sway and torsion were taken from. */
  axes: string;
  units: string;
  torsion: string;
  /** Columns and fields found but not used. */
  dropped: string[];
  /** Things worth checking that did not stop the import. */
  notes: string[];
}

/** importModes(): a modal structure (`structure: { modal }`, add
 * `derivatives` unless given in the options) and the report. */
export interface ImportedModes {
  modal: ModalModel;
  report: ImportModesReport;
}

/** A frame model read from the text of a JSON file (importFrame). */
export interface ImportedFrame {
  frame: FrameModel;
}

export interface DerivativeCurvesOptions {
  /** Only this derivative set (a name in `Case.derivatives`); default all. */
  set?: string;
  /** The reduced velocities U/(NB) to evaluate at; default: spread over the
   * sets' tables and the reduced velocities the wind range reaches. */
  reduced_velocities?: ArrayLike<number>;
  /** How many points when `reduced_velocities` is not given. */
  points?: number;
}

/** One derivative of a set at the requested reduced velocities. */
export interface DerivativeCurve {
  name: DerivativeName;
  values: number[];
  /** true where the value lies outside the table's range (held or
   * extrapolated as the analysis does). */
  extrapolated: boolean[];
}

/** One derivative set evaluated as the analysis evaluates it. */
export interface DerivativeCurveSet {
  /** The set's name in `Case.derivatives`. */
  set: string;
  kind: "table" | "theodorsen" | "quasi_steady";
  /** A table's form; null for Theodorsen and quasi-steady sets. */
  form: TableForm | null;
  /** The reference force of the values (a polimi table's are shown as
   * simiu-scanlan derivatives). */
  convention: Convention;
  /** The directions of the values: the case's convention's. */
  directions: Directions;
  reduced_velocity: number[];
  /** [first, last] reduced velocity of a table; null otherwise. */
  table_range: [number, number] | null;
  derivatives: DerivativeCurve[];
  /** A table's own points; null for Theodorsen and quasi-steady sets. */
  tabulated: { reduced_velocity: number[]; values: { [D in DerivativeName]?: number[] } } | null;
}

/** derivativeCurves(): the derivative sets of a case as curves (for plots). */
export interface DerivativeCurves {
  /** The case's `derivative_convention`; null when it states none. */
  convention: ReportedConvention | null;
  /** The reduced velocities U/(NB) the wind range reaches [lowest, highest];
   * null when the case does not say (no valid structure). */
  reached: [number, number] | null;
  sets: DerivativeCurveSet[];
}

/** The names of the functions a worker pool can call. */
export type FunctionName =
  | "analyze"
  | "sensitivity"
  | "validate"
  | "scanlanCriterion"
  | "bridgeModes"
  | "theodorsenTable"
  | "convertTable"
  | "parseTable"
  | "derivativeCurves"
  | "curvesCsv"
  | "summaryCsv"
  | "mechanismCsv"
  | "sensitivityCsv"
  | "parseShapes"
  | "importFrame"
  | "importModes"
  | "solveFor"
  | "uncertaintySamples"
  | "uncertaintySummary"
  | "uncertaintyFosm"
  | "uncertaintySamplesCsv"
  | "uncertaintyHistogramCsv"
  | "version";

/** A case object or its JSON text. */
export type CaseInput = Case | string;

/** The choices of one run besides the case (docs/api.md, "Run options");
 * every field optional, `undefined` for all defaults. */
export interface RunOptions {
  /** Threads of the native library (1 to 1024); the WebAssembly module
   * always runs on one (a pool runs several modules). */
  threads?: number;
  /** Solve with this method instead of the case's `method`. */
  method?: "pkf" | "eigen";
  /** Refuse the run (`too_large`, before it starts) when its estimated
   * computing time is above this many seconds; no limit without it (the
   * page sets 60). */
  max_run_seconds?: number;
}

/** Analyse a case: the result document (the command-line program's JSON).
 * Throws a PkflutterError for an invalid case (every problem in
 * `error.problems`, run options under `/options`) or a failed computation. */
export declare function analyze(c: CaseInput, options?: RunOptions): AnalysisResult;
/** Analyse a case and differentiate its flutter speed and frequency with
 * respect to every input (table cells, coefficients, modes, masses, air
 * density, deck width) and every derivative curve, exactly (implicit
 * differentiation of the flutter determinant): the result document with
 * `sensitivity` (as `pkflutter --sensitivity`). */
export declare function sensitivity(c: CaseInput, options?: RunOptions): SensitivityResult;
/** Every problem of a case, `[]` when it is valid. Never throws for a bad
 * case, not even for `undefined` or a value JSON cannot hold. */
export declare function validate(c: CaseInput): Problem[];
/** Scanlan's single-mode criterion per mode of the main structure (null where
 * it predicts no flutter in the wind range). */
export declare function scanlanCriterion(c: CaseInput): (Scanlan | null)[];
/** The case with its suspension_bridge structures replaced by the
 * equivalent modal structures (computed frequencies, generalized masses and
 * shapes), as `pkflutter --modes` prints it. Throws a PkflutterError for an
 * invalid case or one without a suspension_bridge. */
export declare function bridgeModes(c: CaseInput): Case;
/** Theodorsen's flat-plate derivatives at reduced velocities U/(NB). */
export declare function theodorsenTable(
  reducedVelocities: ArrayLike<number> | string,
  convention: TableConvention,
): DerivativeTable & { [P in PolimiName]?: number[] };
/** A derivative table in another convention (names or objects: form and
 * directions); the abscissa is kept as given, cells converted row by row
 * (exact at the rows); a non-zero derivative the target lacks is an error,
 * never dropped. */
export declare function convertTable(
  table: DerivativeTable,
  from: TableConvention,
  to: TableConvention,
): DerivativeTable & { [P in PolimiName]?: number[] };
export declare function convertTable(table: CaseTable | string, from: TableConvention, to: TableConvention): CaseTable;
/** A derivative table read from text pasted from a spreadsheet or a CSV/TSV
 * file. */
export declare function parseTable(text: string, options?: ParseTableOptions | null): ParsedTable;
/** The derivative sets of a case evaluated at reduced velocities, as the
 * analysis evaluates them (for plots). */
export declare function derivativeCurves(c: CaseInput, options?: DerivativeCurvesOptions | null): DerivativeCurves;
/** The curves CSV of a result document (as `pkflutter --csv`). */
export declare function curvesCsv(result: AnalysisResult | string): string;
/** The summary CSV of a result document (as `pkflutter --summary-csv`). */
export declare function summaryCsv(result: AnalysisResult | string): string;
/** The flutter-mode CSV of a result document: participation, works, dof
 * shares and deck motion of every flutter point (docs/results.md). */
export declare function mechanismCsv(result: AnalysisResult | string): string;
/** The sensitivity CSV of a result document of `sensitivity`: a row per
 * input, then per derivative curve (as `pkflutter --sensitivity-csv`; only
 * the header when `sensitivity` is null). */
export declare function sensitivityCsv(result: SensitivityResult | string): string;
/** Mode shapes read from pasted text (stations and shape columns). */
export declare function parseShapes(text: string, options?: ParseShapesOptions | null): ParsedShapes;
/** A frame model (`{frame}`) from the text of a JSON file. */
export declare function importFrame(text: string): ImportedFrame;
/** Modes from a finite-element export: `files` the files' texts by the keys
 * of the format (table: nodes, shapes, modes; wawi: modal, element; sap2000:
 * any of tables, coordinates, displacements, frequencies), as
 * `pkflutter --import-modes` reads them; errors name the file, line and
 * column (`/files/shapes/13/uz`). */
/** What the governing flutter speed must equal in solveFor: `margin` ×
 * the case's design speed, or `targetSpeed` in the case's `wind.unit`. */
export type SolveTarget = { margin: number } | { targetSpeed: number };

/** solveFor(): the value found (as `pkflutter --solve-for`, plus `notes`). */
export interface Solved {
  /** The JSON pointer solved for. */
  parameter: string;
  /** Its value at which the governing flutter speed meets the target. */
  value: number;
  /** The governing flutter speed there, m/s. */
  velocity_m_s: number;
  /** `governing.margin` there; null without a design speed. */
  margin: number | null;
  /** Analyses after the one at the case's own value. */
  iterations: number;
  /** Where the critical mode or the governing structure changed (a kink of U_f), in words. */
  notes: string[];
}

/** The value of the one number of the case at JSON pointer `pointer` for
 * which the governing flutter speed meets `target` (docs/solve-for.md:
 * safeguarded Newton steps on the exact derivative, secant where an angle
 * or stage governs, to 1e-9). Throws a PkflutterError when no value in the
 * input's range meets it (`no_convergence`, naming the best value and its
 * margin) or for a bad argument (at `/pointer`, `/target`, or in the case). */
export declare function solveFor(c: CaseInput, pointer: string, target: SolveTarget): Solved;
export declare function importModes(files: { [key: string]: string }, options: ImportModesOptions): ImportedModes;
/** Samples start .. start + count of the case's Monte Carlo run (its
 * `uncertainty` block), for a pool of workers to split the run: sample i
 * depends only on the case and i. */
export declare function uncertaintySamples(c: CaseInput, start: number, count: number): UncertaintySamples;
/** The Monte Carlo summary of collected samples (the `samples` arrays of
 * uncertaintySamples concatenated, in any order): the same as `analyze`
 * gives in `uncertainty.monte_carlo` when every sample is there. */
export declare function uncertaintySummary(c: CaseInput, samples: UncertaintySample[] | string): MonteCarloSummary;
/** The first-order estimate of a case with an `uncertainty` block, with the
 * deterministic flutter speed and the design speed in m/s: analyze's
 * numbers, from the main structure's flutter point alone (no sample, profile
 * angle or stage). */
export declare function uncertaintyFosm(c: CaseInput): FosmEstimate;
/** The samples CSV of a run (the samples of uncertaintySamples from 0,
 * concatenated in order): number, outcome, flutter speed in m/s (as
 * `pkflutter --samples-csv`). */
export declare function uncertaintySamplesCsv(samples: UncertaintySample[] | string): string;
/** The histogram CSV of a Monte Carlo summary: bin edges in m/s and counts
 * (as `pkflutter --histogram-csv`). */
export declare function uncertaintyHistogramCsv(summary: MonteCarloSummary | string): string;
/** The version of pkflutter (the package's and the crate's), e.g. "0.1.0". */
export declare function version(): string;

/** The package's functions by name (what `Pool.call` takes). */
export interface Functions {
  analyze: typeof analyze;
  sensitivity: typeof sensitivity;
  validate: typeof validate;
  scanlanCriterion: typeof scanlanCriterion;
  bridgeModes: typeof bridgeModes;
  theodorsenTable: typeof theodorsenTable;
  convertTable: typeof convertTable;
  parseTable: typeof parseTable;
  derivativeCurves: typeof derivativeCurves;
  curvesCsv: typeof curvesCsv;
  summaryCsv: typeof summaryCsv;
  mechanismCsv: typeof mechanismCsv;
  sensitivityCsv: typeof sensitivityCsv;
  parseShapes: typeof parseShapes;
  importFrame: typeof importFrame;
  importModes: typeof importModes;
  solveFor: typeof solveFor;
  uncertaintySamples: typeof uncertaintySamples;
  uncertaintySummary: typeof uncertaintySummary;
  uncertaintyFosm: typeof uncertaintyFosm;
  uncertaintySamplesCsv: typeof uncertaintySamplesCsv;
  uncertaintyHistogramCsv: typeof uncertaintyHistogramCsv;
  version: typeof version;
}
