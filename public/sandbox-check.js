// A classic script, fetched without CORS: it runs in a sandboxed iframe (opaque origin)
// where the app's module scripts and its Worker cannot load, and says why the page stays
// blank. The flags the embed needs are in docs/embedding-security.md.
(function () {
  if (self.origin !== 'null') return;
  var message = document.createElement('div');
  message.className = 'sandbox-message';
  message.setAttribute('role', 'alert');
  message.textContent =
    'This viewer cannot start in this frame: it is sandboxed without allow-same-origin, so the page has no origin of its own and the browser refuses to load the app\'s scripts and Worker. The embedding page should use sandbox="allow-scripts allow-same-origin" (or no sandbox attribute).';
  var s = message.style;
  s.position = 'fixed';
  s.inset = '0';
  s.margin = 'auto';
  s.height = 'fit-content';
  s.maxWidth = '32em';
  s.padding = '1em';
  s.font = '14px/1.4 system-ui, sans-serif';
  s.background = '#fff4f4';
  s.color = '#700';
  s.border = '1px solid #c00';
  document.body.append(message);
})();
