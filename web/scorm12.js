/* The SCORM 1.2 runtime of dist/wvp-explorer-scorm12.zip (scripts/scorm-package.sh): reports each
 * checked exercise of the assignment to the course's gradebook.
 *
 * A classic script in the SCO page's <head>, so it runs before the explorer reads its address.
 * It finds the LMS's `API` object in the parent windows (up to 7 levels) or the opener, calls
 * LMSInitialize, and listens to `window.wvp.exercise.on('change', …)`. Each check updates
 *   cmi.core.score.raw/min/max   the assignment's score, 0 to 100: each exercise counts the same,
 *                                with the best score of its checks
 *   cmi.core.lesson_status       passed at the mastery score (cmi.student_data.mastery_score, from
 *                                the manifest's adlcp:masteryscore), failed once every exercise
 *                                has been checked below it, incomplete before
 *   cmi.suspend_data             the progress, so that a student who comes back continues
 * and commits. On pagehide it sets cmi.core.session_time and cmi.core.exit and calls LMSFinish.
 * Without an LMS everything works the same and the bar says that nothing is recorded.
 *
 * The assignment comes from the launch address (README, "One file for an LMS"):
 *   ?exercises=world_matrix:3,view_matrix:7   topic ids and seeds, in order; a topic without a
 *                                             seed gets one from the student's id, so each
 *                                             student has a variant of their own
 *   &mastery=80                               the pass mark when the LMS gives none
 * Without `exercises`, every topic once, with the student's seeds.
 *
 * suspend_data: "1;CURRENT;TOPIC:SEED:PERCENT:TRIES,…", an entry per exercise checked at least
 * once (version 1; CURRENT is the index of the exercise shown last, PERCENT its best score as a
 * whole percentage, TRIES at most 99). With at most 100 exercises, seeds of at most 9 digits and
 * topic ids of at most 24 characters it stays under SCORM 1.2's 4,096 characters. */
"use strict";
(function () {
    var MAX_EXERCISES = 100;
    var MAX_SEED = 999999999;
    var MAX_SUSPEND = 4096;
    var DEFAULT_MASTERY = 80;
    var OWN_PARAMS = ["exercises", "mastery"];

    var startedAt = Date.now();
    var problems = [];

    // --- The launch parameters, taken off the address before the explorer reads it --------------

    var query = new URLSearchParams(location.search);
    var setParam = query.get("exercises");
    var masteryParam = query.get("mastery");
    (function stripOwnParams() {
        var kept = new URLSearchParams(location.search);
        var removed = false;
        OWN_PARAMS.forEach(function (name) {
            if (kept.has(name)) {
                kept.delete(name);
                removed = true;
            }
        });
        if (!removed) {
            return;
        }
        // The explorer treats the query as its embed parameters and would list these as ignored.
        var search = kept.toString();
        try {
            history.replaceState(history.state, "", location.pathname + (search ? "?" + search : "") + location.hash);
        } catch (e) {
            // A sandboxed frame may refuse; the explorer then lists the pairs it ignored.
        }
    })();

    // --- The LMS -----------------------------------------------------------------------------

    // SCORM 1.2's search (ADL's run-time environment, 3.3.6.1): this window, then its parents,
    // at most 7 steps up, then the opener and its parents. A frame of another origin cannot be
    // read: that step is skipped.
    function apiIn(win) {
        for (var steps = 0; win && steps <= 7; steps++) {
            try {
                if (win.API && typeof win.API.LMSInitialize === "function") {
                    return win.API;
                }
            } catch (e) {
                // Another origin.
            }
            if (win.parent === win) {
                break;
            }
            win = win.parent;
        }
        return null;
    }

    var api = apiIn(window);
    if (!api) {
        try {
            api = window.opener ? apiIn(window.opener) : null;
        } catch (e) {
            api = null;
        }
    }
    var connected = false;
    if (api) {
        try {
            connected = String(api.LMSInitialize("")) === "true";
        } catch (e) {
            connected = false;
        }
        if (!connected) {
            problems.push("The course did not accept the connection (LMSInitialize): nothing is recorded");
        }
    }

    function get(name) {
        if (!connected) {
            return "";
        }
        try {
            var v = api.LMSGetValue(name);
            return v === null || v === undefined ? "" : String(v);
        } catch (e) {
            return "";
        }
    }

    var refused = {};
    function set(name, value) {
        if (!connected) {
            return false;
        }
        var ok = false;
        var code = "";
        try {
            ok = String(api.LMSSetValue(name, String(value))) === "true";
            code = ok ? "" : String(api.LMSGetLastError());
        } catch (e) {
            code = String(e && e.message || e);
        }
        // Said once per element in the bar, so that a teacher sees what the course did not take.
        if (!ok && !refused[name]) {
            refused[name] = true;
            problems.push("The course did not take " + name + " (error " + code + ")");
        }
        return ok;
    }

    function commit() {
        if (!connected) {
            return;
        }
        try {
            api.LMSCommit("");
        } catch (e) {
            // Nothing to do: the next commit or LMSFinish sends the values again.
        }
    }

    // --- The assignment ----------------------------------------------------------------------

    function numberOr(text, fallback) {
        var n = parseFloat(text);
        return isFinite(n) && n >= 0 && n <= 100 ? n : fallback;
    }

    var mastery = numberOr(get("cmi.student_data.mastery_score"), numberOr(masteryParam, DEFAULT_MASTERY));
    var studentId = get("cmi.core.student_id");

    // FNV-1a, 32 bits: a seed that stays the same for a student and a topic.
    function studentSeed(topic, index) {
        var text = studentId + "\u0000" + topic + "\u0000" + index;
        var h = 0x811c9dc5;
        for (var i = 0; i < text.length; i++) {
            h ^= text.charCodeAt(i);
            h = Math.imul(h, 0x01000193) >>> 0;
        }
        return 1 + (h % 100000);
    }

    // The exercises of the launch address as [{ topic, seed }], unknown topics left out and said.
    function parseSet(text, topics) {
        var known = topics.map(function (t) {
            return t.id;
        });
        var items = text === null ? known : text.split(",");
        var list = [];
        items.forEach(function (item, index) {
            item = item.trim();
            if (!item) {
                return;
            }
            var m = /^([a-z][a-z0-9_]{0,23})(?::(\d{1,9}))?$/.exec(item);
            if (!m || known.indexOf(m[1]) < 0) {
                problems.push("Not an exercise of this explorer: " + item.slice(0, 40));
                return;
            }
            var seed = m[2] === undefined ? studentSeed(m[1], index) : Math.min(parseInt(m[2], 10), MAX_SEED);
            list.push({ topic: m[1], seed: seed, percent: 0, tries: 0 });
        });
        if (list.length > MAX_EXERCISES) {
            problems.push("An assignment holds at most " + MAX_EXERCISES + " exercises: the first " + MAX_EXERCISES + " are used");
            list = list.slice(0, MAX_EXERCISES);
        }
        return list;
    }

    function encode(state) {
        var entries = state.set.filter(function (e) {
            return e.tries > 0;
        }).map(function (e) {
            return e.topic + ":" + e.seed + ":" + e.percent + ":" + Math.min(e.tries, 99);
        });
        return "1;" + state.current + ";" + entries.join(",");
    }

    // Progress from suspend_data, onto the exercises of the same topic and seed.
    function decode(text, state) {
        var parts = String(text || "").split(";");
        if (parts.length !== 3 || parts[0] !== "1") {
            return;
        }
        var current = parseInt(parts[1], 10);
        if (current >= 0 && current < state.set.length) {
            state.current = current;
        }
        parts[2].split(",").forEach(function (entry) {
            var f = entry.split(":");
            if (f.length !== 4) {
                return;
            }
            state.set.forEach(function (e) {
                if (e.topic === f[0] && String(e.seed) === f[1]) {
                    e.percent = Math.max(0, Math.min(100, parseInt(f[2], 10) || 0));
                    e.tries = Math.max(0, Math.min(99, parseInt(f[3], 10) || 0));
                }
            });
        });
    }

    function scoreOf(state) {
        if (state.set.length === 0) {
            return 0;
        }
        var sum = state.set.reduce(function (s, e) {
            return s + e.percent;
        }, 0);
        return Math.round((sum / state.set.length) * 100) / 100;
    }

    function statusOf(state) {
        var score = scoreOf(state);
        if (score >= mastery) {
            return "passed";
        }
        var all = state.set.every(function (e) {
            return e.tries > 0;
        });
        return all ? "failed" : "incomplete";
    }

    function report(state) {
        var data = encode(state);
        if (data.length > MAX_SUSPEND) {
            // Cannot happen within the limits above; keep the LMS's limit all the same.
            data = data.slice(0, data.lastIndexOf(",", MAX_SUSPEND));
        }
        set("cmi.core.score.min", "0");
        set("cmi.core.score.max", "100");
        set("cmi.core.score.raw", String(scoreOf(state)));
        set("cmi.core.lesson_status", statusOf(state));
        set("cmi.suspend_data", data);
        commit();
    }

    // --- Session time and the end ------------------------------------------------------------

    function pad(n, width) {
        var s = String(n);
        while (s.length < width) {
            s = "0" + s;
        }
        return s;
    }

    // CMITimespan: HHHH:MM:SS.SS.
    function timespan(ms) {
        var cs = Math.max(0, Math.round(ms / 10));
        var h = Math.min(9999, Math.floor(cs / 360000));
        var m = Math.floor(cs / 6000) % 60;
        var s = Math.floor(cs / 100) % 60;
        return pad(h, 4) + ":" + pad(m, 2) + ":" + pad(s, 2) + "." + pad(cs % 100, 2);
    }

    var finished = false;
    function finish() {
        if (!connected || finished) {
            return;
        }
        finished = true;
        set("cmi.core.session_time", timespan(Date.now() - startedAt));
        // "suspend" keeps suspend_data for the student's next visit in the same attempt.
        set("cmi.core.exit", "suspend");
        commit();
        try {
            api.LMSFinish("");
        } catch (e) {
            // The frame is going away: nothing more can be said.
        }
    }
    window.addEventListener("pagehide", finish);
    // Older LMS frames remove the SCO without pagehide in some browsers.
    window.addEventListener("beforeunload", finish);

    // --- The bar: where the student is, and whether anything is recorded ---------------------

    var bar = null;
    var barText = null;
    var barNote = null;
    var prev = null;
    var next = null;

    function button(label, onClick) {
        var b = document.createElement("button");
        b.type = "button";
        b.textContent = label;
        b.addEventListener("click", onClick);
        return b;
    }

    function makeBar(state, titles) {
        var style = document.createElement("style");
        style.textContent =
            "#wvp-scorm{position:fixed;right:.5rem;bottom:.5rem;z-index:20;max-width:min(34rem,95vw);" +
            "padding:.35rem .6rem;border-radius:6px;font:13px/1.35 system-ui,sans-serif;" +
            "background:rgba(32,32,32,.92);color:#f0f0f0;display:flex;flex-wrap:wrap;gap:.25rem .5rem;align-items:center}" +
            "#wvp-scorm button{font:inherit;padding:.1rem .5rem}" +
            "#wvp-scorm .note{flex-basis:100%;opacity:.85}" +
            "@media (prefers-color-scheme: light){#wvp-scorm{background:rgba(250,250,250,.95);color:#1a1a1a;border:1px solid #bbb}}";
        document.head.appendChild(style);
        bar = document.createElement("div");
        bar.id = "wvp-scorm";
        bar.setAttribute("role", "region");
        bar.setAttribute("aria-label", "Assignment");
        prev = button("Previous", function () {
            go(state, titles, state.current - 1);
        });
        next = button("Next", function () {
            go(state, titles, state.current + 1);
        });
        barText = document.createElement("span");
        barText.setAttribute("role", "status");
        barNote = document.createElement("span");
        barNote.className = "note";
        bar.appendChild(prev);
        bar.appendChild(barText);
        bar.appendChild(next);
        bar.appendChild(barNote);
        document.body.appendChild(bar);
    }

    function showBar(state, titles) {
        if (!bar) {
            makeBar(state, titles);
        }
        var e = state.set[state.current];
        var note = connected
            ? "Your course records each check: score " + scoreOf(state) + " of 100, " + statusOf(state)
            : "Not opened from a course: nothing is recorded";
        if (problems.length) {
            note += ". " + problems.join(". ");
        }
        barNote.textContent = note;
        if (!e) {
            barText.textContent = state.ready ? "This assignment has no exercises" : "Starting the exercises…";
            prev.disabled = next.disabled = true;
            return;
        }
        barText.textContent = "Exercise " + (state.current + 1) + " of " + state.set.length + ": " +
            (titles[e.topic] || e.topic) + ", variant " + e.seed +
            (e.tries ? " (best " + e.percent + " %)" : "");
        prev.disabled = state.current <= 0;
        next.disabled = state.current >= state.set.length - 1;
    }

    function go(state, titles, index) {
        if (index < 0 || index >= state.set.length) {
            return;
        }
        state.current = index;
        var e = state.set[index];
        var started = window.wvp.exercise.start(e.topic, e.seed);
        if (started && started.ok === false) {
            problems.push("Could not open " + e.topic + ": " + started.error);
        }
        showBar(state, titles);
        // Where the student is counts as progress: a student who comes back lands here.
        if (state.set.some(function (x) {
            return x.tries > 0;
        })) {
            set("cmi.suspend_data", encode(state));
            commit();
        }
    }

    // The engine's topic (its id, or a serde variant name such as "WorldMatrix") as an id.
    function topicId(topic) {
        if (topic && typeof topic === "object") {
            topic = topic.id;
        }
        return String(topic).replace(/([a-z0-9])([A-Z])/g, "$1_$2").toLowerCase();
    }

    function onCheck(state, titles, r) {
        if (!r || !(r.max > 0)) {
            return;
        }
        var topic = topicId(r.topic);
        var index = -1;
        state.set.forEach(function (e, i) {
            if (index < 0 && e.topic === topic && e.seed === Number(r.seed)) {
                index = i;
            }
        });
        if (index < 0) {
            // Practice outside the assignment is not graded.
            showBar(state, titles);
            return;
        }
        var e = state.set[index];
        e.tries += 1;
        e.percent = Math.max(e.percent, Math.round((100 * Math.max(0, r.score)) / r.max));
        state.current = index;
        report(state);
        showBar(state, titles);
    }

    // --- Start once the explorer has ---------------------------------------------------------

    // Filled in once the explorer has started; the bar shows from the start.
    var state = { set: [], current: 0, ready: false };
    var titles = {};

    function begin(ex) {
        var topics = ex.topics() || [];
        topics.forEach(function (t) {
            titles[t.id] = t.title;
        });
        state.set = parseSet(setParam, topics);
        state.ready = true;
        decode(get("cmi.suspend_data"), state);
        window.wvpScorm.state = state;
        if (connected) {
            var status = get("cmi.core.lesson_status");
            if (status === "" || status === "not attempted") {
                set("cmi.core.lesson_status", "incomplete");
                commit();
            }
        }
        ex.on("change", function (r) {
            onCheck(state, titles, r);
        });
        if (state.set.length) {
            go(state, titles, state.current);
        } else {
            showBar(state, titles);
        }
    }

    window.wvpScorm = {
        connected: connected,
        mastery: mastery,
        encode: encode,
        decode: decode,
        timespan: timespan,
        state: null,
    };

    function earlyBar() {
        if (!bar && !state.ready) {
            showBar(state, titles);
        }
    }
    if (document.readyState === "loading") {
        document.addEventListener("DOMContentLoaded", earlyBar);
    } else {
        earlyBar();
    }

    var waited = 0;
    (function waitForExplorer() {
        var ex = window.wvp && window.wvp.exercise;
        if (ex && typeof ex.on === "function" && typeof ex.start === "function") {
            begin(ex);
            return;
        }
        waited += 100;
        if (waited > 120000) {
            return;
        }
        setTimeout(waitForExplorer, 100);
    })();
})();
