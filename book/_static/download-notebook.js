// The page's download button links to the notebook with target="_blank", so a
// browser opens it in a new tab and, depending on the server's Content-Type, shows
// the JSON as text instead of saving it. With the download attribute it saves the
// file under its own name (e.g. 01-complex.ipynb), from any web server.
document.addEventListener("DOMContentLoaded", () => {
  const buttons = "a.btn-download-source-button, a.btn-download-notebook-button";
  for (const a of document.querySelectorAll(buttons)) {
    if (new URL(a.href).pathname.endsWith(".ipynb")) {
      a.setAttribute("download", "");
      a.removeAttribute("target");
    }
  }
});
