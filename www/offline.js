// The page as an offline app: registers the service worker (sw.js), and when
// a newer version of the page has been installed beside the one running,
// says so with a button that switches to it (the page reloads once the new
// version has taken over). Only fixed text is shown.

/** The banner that offers the newer version. @param {ServiceWorker} waiting */
function offerUpdate(waiting) {
  if (document.querySelector('[data-testid="update"]')) return;
  const bar = document.createElement("div");
  bar.className = "update-banner";
  bar.dataset.testid = "update";
  bar.setAttribute("role", "status");
  const text = document.createElement("span");
  text.textContent = "A newer version of pkflutter is available. ";
  const button = document.createElement("button");
  button.type = "button";
  button.textContent = "Use it (reload)";
  button.addEventListener("click", () => waiting.postMessage("take-over"));
  bar.append(text, button);
  document.body.prepend(bar);
}

/** Register sw.js; a no-op where service workers are not available. */
export async function registerOffline() {
  if (!("serviceWorker" in navigator) || !window.isSecureContext) return;
  let reloading = false;
  const hadController = navigator.serviceWorker.controller !== null;
  navigator.serviceWorker.addEventListener("controllerchange", () => {
    // the first install takes control of this page without a reload; a newer version does reload
    if (!hadController || reloading) return;
    reloading = true;
    location.reload();
  });
  try {
    const registration = await navigator.serviceWorker.register("sw.js");
    const watch = (/** @type {ServiceWorker | null} */ worker) => {
      if (!worker) return;
      worker.addEventListener("statechange", () => {
        if (worker.state === "installed" && navigator.serviceWorker.controller) offerUpdate(worker);
      });
    };
    if (registration.waiting && navigator.serviceWorker.controller) offerUpdate(registration.waiting);
    watch(registration.installing);
    registration.addEventListener("updatefound", () => watch(registration.installing));
  } catch {
    /* the page works online without it */
  }
}
