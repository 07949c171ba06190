// pkflutter's service worker: after one visit the page loads and computes
// with the network off. It caches every file of the page (the list and its
// version are offline-files.js, written by scripts/offline.mjs when the page
// is prepared) and answers from that cache; a new version of the page
// (another offline-files.js) installs beside it and waits until the page,
// told by offline.js, asks it to take over. No third-party code.
importScripts("offline-files.js");

const { version, files } = PKFLUTTER_OFFLINE;
const CACHE = `pkflutter-${version}`;

self.addEventListener("install", (event) => {
  event.waitUntil(caches.open(CACHE).then((cache) => cache.addAll(files)));
});

self.addEventListener("activate", (event) => {
  event.waitUntil(
    caches
      .keys()
      .then((keys) =>
        Promise.all(keys.filter((k) => k.startsWith("pkflutter-") && k !== CACHE).map((k) => caches.delete(k))),
      )
      .then(() => self.clients.claim()),
  );
});

self.addEventListener("fetch", (event) => {
  const request = event.request;
  if (request.method !== "GET" || new URL(request.url).origin !== self.location.origin) return;
  event.respondWith(
    caches.open(CACHE).then(async (cache) => (await cache.match(request, { ignoreSearch: true })) ?? fetch(request)),
  );
});

self.addEventListener("message", (event) => {
  if (event.data === "take-over") self.skipWaiting();
});
