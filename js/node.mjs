// pkflutter under Node for `import`: the same module instance as
// `require("pkflutter")` (js/node.cjs), with named exports.
import pk from "./node.cjs";

export const {
  analyze,
  sensitivity,
  validate,
  scanlanCriterion,
  bridgeModes,
  theodorsenTable,
  convertTable,
  parseTable,
  derivativeCurves,
  curvesCsv,
  summaryCsv,
  mechanismCsv,
  sensitivityCsv,
  parseShapes,
  importFrame,
  importModes,
  solveFor,
  uncertaintySamples,
  uncertaintySummary,
  uncertaintyFosm,
  uncertaintySamplesCsv,
  uncertaintyHistogramCsv,
  version,
  PkflutterError,
  init,
  initSync,
} = pk;

export default init;
