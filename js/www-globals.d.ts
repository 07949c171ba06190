// For `npm run typecheck:www` only (tsconfig.www.json; not part of the
// package): globals of the page that no module declares. uPlot is loaded as
// a classic script (www/vendor/uPlot.iife.min.js); the page uses it loosely.
declare global {
  // eslint-disable-next-line no-var
  var uPlot: any;
}
export {};
