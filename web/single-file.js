/* Only in dist/wvp-explorer.html (scripts/build-web.sh --single-file): the explorer's JavaScript
 * glue and its wasm (gzip, base64) are in the page itself, so it works opened from file:// and
 * requests nothing. web/boot.js calls this instead of importing ./pkg/. */
"use strict";
window.wvpInline = function () {
    function textOf(id) {
        var el = document.getElementById(id);
        if (!el) {
            throw new Error("the page lacks its #" + id + " part");
        }
        return el.textContent;
    }
    if (typeof DecompressionStream !== "function") {
        return Promise.reject(new Error("This browser cannot unpack the explorer (no DecompressionStream)"));
    }
    return Promise.resolve().then(function () {
        // atob skips the line breaks of the base64 text.
        var packed = atob(textOf("wvp-wasm"));
        var bytes = new Uint8Array(packed.length);
        for (var i = 0; i < packed.length; i++) {
            bytes[i] = packed.charCodeAt(i);
        }
        var wasm = new Response(new Blob([bytes]).stream().pipeThrough(new DecompressionStream("gzip")))
            .arrayBuffer();
        var glueUrl = URL.createObjectURL(new Blob([textOf("wvp-glue")], { type: "text/javascript" }));
        return Promise.all([import(glueUrl), wasm]).then(function (parts) {
            URL.revokeObjectURL(glueUrl);
            var module = parts[0];
            return module.default({ module_or_path: parts[1] }).then(function () {
                return module;
            });
        });
    });
};
