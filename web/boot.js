/* Starts the explorer, explains in words when it cannot, and answers a course page's
 * postMessage calls.
 *
 * A classic script (not a module), so that it runs, and can explain, in browsers without modules
 * or WebAssembly; a file of its own, so that the page needs no inline script and works under
 * `Content-Security-Policy: default-src 'self'; script-src 'self' 'wasm-unsafe-eval';
 * style-src 'self'`. The single-file build (scripts/build-web.sh --single-file) inlines it and
 * defines `window.wvpInline`, which loads the module from the page itself. */
"use strict";
(function () {
    var canvas = document.getElementById("wvp-canvas");
    var statusBox = document.getElementById("wvp-status");
    // See .slow in web/style.css: the spinner turns only after a second without a start.
    var slowStart = setTimeout(function () {
        statusBox.classList.add("slow");
    }, 1000);

    // Replace the canvas with a short message; `detail` is shown as plain text.
    function fail(title, hint, detail) {
        clearTimeout(slowStart);
        if (canvas.parentNode) {
            canvas.parentNode.removeChild(canvas);
        }
        statusBox.textContent = "";
        statusBox.className = "status failed";
        statusBox.setAttribute("role", "alert");
        var p = document.createElement("p");
        p.className = "title";
        p.textContent = title;
        statusBox.appendChild(p);
        if (detail) {
            var pre = document.createElement("pre");
            pre.textContent = String(detail);
            statusBox.appendChild(pre);
        }
        if (hint) {
            var h = document.createElement("p");
            h.className = "hint";
            h.textContent = hint;
            statusBox.appendChild(h);
        }
    }

    function hasWebGl2() {
        try {
            return !!document.createElement("canvas").getContext("webgl2");
        } catch (e) {
            return false;
        }
    }

    var modernBrowser = "Use a recent Chrome, Edge, Firefox or Safari";
    var inline = typeof window.wvpInline === "function" ? window.wvpInline : null;

    if (typeof WebAssembly !== "object" || typeof WebAssembly.instantiate !== "function") {
        fail("This browser cannot run WebAssembly", modernBrowser + ", or ask your administrator to allow WebAssembly");
        return;
    }
    // Only whether the APIs exist: creating a context here would slow down the start.
    // A browser that has them but cannot use them makes `start` reject (see below).
    if (!("gpu" in navigator) && typeof WebGL2RenderingContext === "undefined") {
        fail("This browser has neither WebGPU nor WebGL2", modernBrowser + " with hardware acceleration turned on");
        return;
    }
    if (location.protocol === "file:" && !inline) {
        fail("The explorer must be served over HTTP",
            "Run scripts/serve.sh and open the address it prints, or build the single file (scripts/build-web.sh --single-file)");
        return;
    }

    var bridge = messageBridge();

    // The module and its wasm: from ./pkg/ beside the page (resolved against the page, not this
    // script), or from the page itself in the single-file build. The wasm's address is given:
    // the glue that wasm-bindgen's library writes has no default for it.
    function loadModule() {
        if (inline) {
            return inline();
        }
        var pkg = new URL("pkg/", document.baseURI);
        return import(new URL("wvp_web.js", pkg).href).then(function (wasm) {
            return wasm.default({ module_or_path: new URL("wvp_web_bg.wasm", pkg) }).then(function () {
                return wasm;
            });
        });
    }

    // The marks let scripts/measure.sh split the time to the first frame into phases.
    performance.mark("wvp-boot");
    loadModule().then(function (wasm) {
        performance.mark("wvp-wasm-ready");
        var handle = new wasm.WebHandle();
        var stopped = false;

        function checkForPanic() {
            if (stopped) {
                return;
            }
            if (handle.has_panicked()) {
                stopped = true;
                fail("The explorer has crashed", "Reload the page to try again", handle.panic_message());
                return;
            }
            setTimeout(checkForPanic, 500);
        }
        checkForPanic();

        return handle.start(canvas).then(function () {
            performance.mark("wvp-started");
            clearTimeout(slowStart);
            statusBox.textContent = "";
            statusBox.className = "status";
            bridge.started();
        }, function (err) {
            stopped = true;
            if (handle.has_panicked()) {
                fail("The explorer has crashed", "Reload the page to try again", handle.panic_message());
            } else if (!hasWebGl2()) {
                fail("This browser cannot use WebGPU or WebGL2", modernBrowser + " with hardware acceleration turned on", err);
            } else {
                fail("The explorer could not start", "Reload the page to try again", err);
            }
        });
    }).catch(function (err) {
        fail("The explorer could not be loaded",
            inline ? modernBrowser : "Check your connection and reload the page", err);
    });

    /* window.wvp through postMessage, for a course page on another origin (README, "postMessage").
     *
     *   host → explorer  { type: "wvp:call", id, method, args }
     *                    method: "trace" | "getScene" | "setScene" | "state" | "subscribe" | "unsubscribe"
     *   explorer → host  { type: "wvp:result", id, result }   or   { type: "wvp:error", id, error }
     *                    { type: "wvp:ready" }                once, when calls can be answered
     *                    { type: "wvp:change", scene }        after each change, once subscribed
     *
     * Calls that arrive before the explorer has started are answered once it has. */
    function messageBridge() {
        var ready = false;
        var waiting = [];
        var subscribers = [];
        var unsubscribe = null;

        // A page opened from file:// (or a sandboxed frame) has the origin "null", which
        // postMessage cannot target by name.
        function targetOf(origin) {
            return origin && origin !== "null" ? origin : "*";
        }

        function reply(event, message) {
            try {
                event.source.postMessage(message, targetOf(event.origin));
            } catch (err) {
                // A message that cannot be cloned: say why instead of dropping the call.
                event.source.postMessage({ type: "wvp:error", id: message.id, error: String(err) },
                    targetOf(event.origin));
            }
        }

        function sameSubscriber(event) {
            return function (s) {
                return s.source === event.source && s.origin === event.origin;
            };
        }

        function tellSubscribers(scene) {
            subscribers.forEach(function (s) {
                s.source.postMessage({ type: "wvp:change", scene: scene }, targetOf(s.origin));
            });
        }

        var methods = {
            trace: function () {
                return JSON.parse(window.wvp.trace());
            },
            getScene: function () {
                return window.wvp.getScene();
            },
            setScene: function (args) {
                return window.wvp.setScene(args[0]);
            },
            state: function () {
                return window.wvp.state();
            },
            subscribe: function (args, event) {
                if (args[0] !== undefined && args[0] !== "change") {
                    throw new Error("the only event is 'change'");
                }
                if (!subscribers.some(sameSubscriber(event))) {
                    subscribers.push({ source: event.source, origin: event.origin });
                }
                if (!unsubscribe) {
                    unsubscribe = window.wvp.on("change", tellSubscribers);
                }
                return true;
            },
            unsubscribe: function (args, event) {
                var match = sameSubscriber(event);
                subscribers = subscribers.filter(function (s) {
                    return !match(s);
                });
                if (subscribers.length === 0 && unsubscribe) {
                    unsubscribe();
                    unsubscribe = null;
                }
                return true;
            },
        };

        function answer(event) {
            var call = event.data;
            var method = Object.prototype.hasOwnProperty.call(methods, call.method) ? methods[call.method] : null;
            if (!method) {
                reply(event, { type: "wvp:error", id: call.id, error: "unknown method " + JSON.stringify(call.method) });
                return;
            }
            try {
                var args = Array.isArray(call.args) ? call.args : [];
                reply(event, { type: "wvp:result", id: call.id, result: method(args, event) });
            } catch (err) {
                reply(event, { type: "wvp:error", id: call.id, error: String(err && err.message || err) });
            }
        }

        window.addEventListener("message", function (event) {
            var data = event.data;
            if (!data || typeof data !== "object" || data.type !== "wvp:call" || !event.source) {
                return;
            }
            if (ready) {
                answer(event);
            } else {
                waiting.push(event);
            }
        });

        return {
            started: function () {
                ready = true;
                waiting.splice(0).forEach(answer);
                if (window.parent !== window) {
                    // Carries no data, so any host may hear it.
                    window.parent.postMessage({ type: "wvp:ready" }, "*");
                }
            },
        };
    }
})();
