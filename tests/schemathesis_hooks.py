"""Schemathesis hooks for tests/schemathesis.rs (loaded through SCHEMATHESIS_HOOKS).

POST /solve/batch also takes and answers application/x-ndjson: one JSON document per
line. The spec describes such a body by the schema of one line (a /solve request, and
a batch result), so a generated value is sent as one line, and a one-line answer is
read back as that line's object for the schema checks.
"""

import json

import schemathesis


@schemathesis.serializer("application/x-ndjson")
def ndjson_line(ctx, value):
    return (json.dumps(value) + "\n").encode()


@schemathesis.deserializer("application/x-ndjson")
def ndjson_answer(ctx, response):
    lines = [line for line in response.content.decode("utf-8").splitlines() if line.strip()]
    if len(lines) != 1:
        raise ValueError(f"expected one NDJSON line for one item, got {len(lines)}")
    return json.loads(lines[0])
