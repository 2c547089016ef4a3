// PersonalTailor's service worker: precaches the app and its weights so that it works offline,
// and keeps each sample once it has been opened, and the WebGPU module once the network worker
// fetched it (only visits with a hardware WebGPU adapter do). The build
// (web/build/write-service-worker.sh) fills in VERSION and PRECACHE from the files it produced,
// hashed names included (samples and the WebGPU module left out); a new build changes VERSION and
// so installs afresh.
const VERSION = "unbuilt";
const PRECACHE = [];
const CACHE_PREFIX = "personaltailor-";
const CACHE = CACHE_PREFIX + VERSION;

self.addEventListener("install", (event) => {
  event.waitUntil(
    (async () => {
      const cache = await caches.open(CACHE);
      const urls = ["./", ...PRECACHE];
      await cache.addAll(urls.map((url) => new Request(url, { cache: "reload" })));
      await self.skipWaiting();
    })(),
  );
});

self.addEventListener("activate", (event) => {
  event.waitUntil(
    (async () => {
      for (const key of await caches.keys()) {
        if (key.startsWith(CACHE_PREFIX) && key !== CACHE) {
          await caches.delete(key);
        }
      }
      await self.clients.claim();
    })(),
  );
});

self.addEventListener("fetch", (event) => {
  const request = event.request;
  if (request.method !== "GET" || new URL(request.url).origin !== self.location.origin) {
    return;
  }
  event.respondWith(request.mode === "navigate" ? pageFromNetwork(request) : assetFromCache(request));
});

// Pages come from the network while it answers, so an update shows at once; offline, from the cache.
async function pageFromNetwork(request) {
  try {
    return await fetch(request);
  } catch (offline) {
    const cache = await caches.open(CACHE);
    const cached = (await cache.match(request, { ignoreSearch: true })) || (await cache.match("./"));
    if (cached) {
      return cached;
    }
    throw offline;
  }
}

// Assets have content-hashed names or belong to this version: the cache is always right for them.
// What is not cached yet (a sample opened for the first time, the WebGPU module) is kept once
// fetched.
async function assetFromCache(request) {
  const cache = await caches.open(CACHE);
  const cached = await cache.match(request, { ignoreSearch: true });
  if (cached) {
    return cached;
  }
  const response = await fetch(request);
  const path = new URL(request.url).pathname;
  if (response.ok && (path.includes("/samples/") || path.includes("/web_gpu"))) {
    await cache.put(request, response.clone());
  }
  return response;
}
