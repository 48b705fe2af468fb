"""JUnit XML of the verdicts, for CI systems that display test reports.

One <testsuite> per paper, one <testcase> per claim (classname = paper id, name = claim id).
A <failure> means exactly what makes ``check --baseline`` exit 1: the verdict differs from
the baseline (a claim new to the baseline, or one that disappeared, differs too).  Without a
baseline nothing fails: a refuted claim is a finding about the paper, not a broken build, so
the verdict goes into the testcase's <properties> and the derivation into <system-out>.
The refuted / gap / inconclusive claims a claim's argument rests on (its record's
``rests_on``) are one ``rests_on`` property each and lines of <system-out>, also for a
verified claim: "rests on refuted claim X (via Y)".

>>> doc = {"papers": [{"id": "p", "title": "T", "claims": [{"id": "c", "kind": "mask",
...        "verdict": "refuted", "method": "exact", "stated": {}, "derived": {},
...        "evidence": ["a_0 = 1, not 2"], "correction": None, "seconds": None}]}]}
>>> xml = junit_xml(doc, {"p/c": "verified"})
>>> 'message="verdict changed: baseline verified, now refuted' in xml
True
>>> "<failure" in junit_xml(doc)
False
"""
from __future__ import annotations

import json
import re
import xml.etree.ElementTree as ET

from .graph import rest_text

# Characters XML 1.0 cannot carry at all (a checker's text should never hold them).
_INVALID = re.compile("[\x00-\x08\x0b\x0c\x0e-\x1f\ufffe\uffff]")


def _text(value) -> str:
    return _INVALID.sub("?", value if isinstance(value, str) else
                        json.dumps(value, ensure_ascii=False, sort_keys=True, default=str))


def _derivation(c: dict) -> str:
    lines = [f"verdict: {c['verdict']} ({c['method']})",
             f"stated: {_text(c.get('stated'))}", f"derived: {_text(c.get('derived'))}"]
    lines += [f"  {line}" for line in c.get("evidence") or ()]
    if c.get("correction"):
        lines.append(f"correction: {c['correction']}")
    lines += [rest_text(e) for e in c.get("rests_on") or ()]
    return _text("\n".join(lines))


def junit_xml(doc: dict, baseline: dict[str, str] | None = None) -> str:
    """The JUnit XML text; ``baseline`` maps 'paper-id/claim-id' to the expected verdict.

    One pass that builds the document top-down (suite, case, failure, properties, output),
    in the order the readers of JUnit files expect; kept whole so the order is visible."""
    root = ET.Element("testsuites", name="subdivision-verify")
    total = failed = 0
    seen = set()
    for paper in doc["papers"]:
        suite = ET.SubElement(root, "testsuite", name=paper["id"])
        props = ET.SubElement(suite, "properties")
        for key in ("title", "source", "file"):
            if paper.get(key):
                ET.SubElement(props, "property", name=key, value=_text(paper[key]))
        n = fails = 0
        seconds = 0.0
        for c in paper["claims"]:
            key = f"{paper['id']}/{c['id']}"
            seen.add(key)
            case = ET.SubElement(suite, "testcase", classname=paper["id"], name=c["id"])
            if c.get("seconds") is not None:
                case.set("time", f"{c['seconds']:.3f}")
                seconds += c["seconds"]
            cp = ET.SubElement(case, "properties")
            for name in ("verdict", "method", "kind", "location"):
                if c.get(name):
                    ET.SubElement(cp, "property", name=name, value=_text(c[name]))
            for entry in c.get("rests_on") or ():
                ET.SubElement(cp, "property", name="rests_on", value=_text(rest_text(entry)))
            if c.get("interpretation"):
                ET.SubElement(cp, "property", name="interpretation", value=_text(c["interpretation"]))
            for r in c.get("readings") or ():
                ET.SubElement(cp, "property", name="reading",
                              value=_text(f"{r['name']}: {r['verdict']}"))
            expected = baseline.get(key) if baseline is not None else None
            if baseline is not None:
                ET.SubElement(cp, "property", name="baseline", value=expected or "(absent)")
            if baseline is not None and expected != c["verdict"]:
                fails += 1
                fail = ET.SubElement(case, "failure", type="verdict-changed",
                                     message=f"verdict changed: baseline {expected or '(absent)'}, "
                                             f"now {c['verdict']}; " + _text(c.get("correction")
                                                                             or "; ".join(c.get("evidence") or ())))
                fail.text = _derivation(c)
            elif c["verdict"] != "verified" or c.get("rests_on"):
                ET.SubElement(case, "system-out").text = _derivation(c)
            n += 1
            for r in c.get("readings") or ():       # each other reading is gated like a claim
                rkey = f"{key}#{r['name']}"
                seen.add(rkey)
                rcase = ET.SubElement(suite, "testcase", classname=paper["id"],
                                      name=f"{c['id']}#{r['name']}")
                if c.get("seconds") is not None:      # the claim's time includes its readings
                    rcase.set("time", "0.000")
                rp = ET.SubElement(rcase, "properties")
                for name in ("verdict", "method", "kind"):
                    ET.SubElement(rp, "property", name=name, value=_text(r[name]))
                expected = baseline.get(rkey) if baseline is not None else None
                if baseline is not None and expected != r["verdict"]:
                    fails += 1
                    fail = ET.SubElement(rcase, "failure", type="verdict-changed",
                                         message=f"verdict of the reading changed: baseline "
                                                 f"{expected or '(absent)'}, now {r['verdict']}")
                    fail.text = _derivation(r)
                n += 1
        suite.set("tests", str(n))
        suite.set("failures", str(fails))
        suite.set("errors", "0")
        suite.set("skipped", "0")
        if any(c.get("seconds") is not None for c in paper["claims"]):
            suite.set("time", f"{seconds:.3f}")
        total, failed = total + n, failed + fails
    # Baseline entries with no claim any more: the gate fails on them, so the report does too.
    gone = sorted(set(baseline or {}) - seen)
    if gone:
        suite = ET.SubElement(root, "testsuite", name="baseline", tests=str(len(gone)),
                              failures=str(len(gone)), errors="0", skipped="0")
        for key in gone:
            paper_id, _, claim_id = key.partition("/")
            case = ET.SubElement(suite, "testcase", classname=paper_id, name=claim_id)
            ET.SubElement(case, "failure", type="claim-missing",
                          message=f"in the baseline as {baseline[key]}, but no such claim was checked")
        total, failed = total + len(gone), failed + len(gone)
    root.set("tests", str(total))
    root.set("failures", str(failed))
    root.set("errors", "0")
    ET.indent(root)
    return '<?xml version="1.0" encoding="utf-8"?>\n' + ET.tostring(root, encoding="unicode") + "\n"
