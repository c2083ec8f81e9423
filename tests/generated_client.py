"""Calls every operation of the spec through a client that openapi-python-client
generated from it (run by tests/spec_tools.rs).

Usage: python3 generated_client.py SPEC BASE_URL, with the generated package
`bangbang_client` on PYTHONPATH. Prints one line per operation; exits non-zero on the
first operation that fails, and when the spec has an operation this script does not
know how to call.
"""

import importlib
import math
import sys

import yaml

import bangbang_client
from bangbang_client import models

# The question every operation is asked. Its answer, worked by hand: the state is
# above the switching curve (x0 > -v0|v0| / (2 u_max)), so the control is -u_max and
# then +u_max, and t_final = (v0 + 2 sqrt(v0^2 / 2 + u_max x0)) / u_max.
QUESTION = {"x0": 8.0, "v0": 2.0, "u_max": 3.0}
T_FINAL = (2.0 + 2.0 * math.sqrt(2.0**2 / 2 + 3.0 * 8.0)) / 3.0


def check_answer(operation_id, parsed):
    """What each kind of answer must say about QUESTION."""
    if operation_id == "healthz":
        assert parsed == "ok", parsed
    elif isinstance(parsed, models.BatchAnswer):
        # The batch is QUESTION once: one result, the solution.
        assert parsed.errors == 0 and len(parsed.results) == 1, parsed
        assert math.isclose(parsed.results[0].solution.t_final, T_FINAL, rel_tol=1e-12)
    elif isinstance(parsed, models.Oembed):
        # The embed of the page that shows QUESTION carries QUESTION.
        assert parsed.type_ == "rich" and "/embed?x0=8.0&amp;v0=2.0&amp;u_max=3.0" in parsed.html, parsed
    elif isinstance(parsed, models.Solution):
        assert math.isclose(parsed.t_final, T_FINAL, rel_tol=1e-12), parsed.t_final
    elif isinstance(parsed, models.Trajectory):
        assert math.isclose(parsed.t[-1], T_FINAL, rel_tol=1e-12), parsed.t[-1]
    elif isinstance(parsed, models.Simulation):
        pass  # a typed answer is what this test is about; tests/simulate.rs checks the physics
    else:
        raise AssertionError(f"{operation_id}: an unexpected answer {parsed!r}")


def main(spec_path, base_url):
    with open(spec_path, encoding="utf-8") as spec_file:
        spec = yaml.safe_load(spec_file)
    client = bangbang_client.Client(base_url=base_url, raise_on_unexpected_status=True)
    called = 0
    for path, item in spec["paths"].items():
        for method, operation in item.items():
            if method not in ("get", "post"):
                continue
            operation_id = operation["operationId"]
            tag = operation["tags"][0]
            module = importlib.import_module(f"bangbang_client.api.{tag}.{operation_id}")
            kwargs = {}
            # oEmbed is asked about the page that shows QUESTION.
            page = f"{base_url}/?" + "&".join(f"{k}={v}" for k, v in QUESTION.items())
            for parameter in operation.get("parameters", []):
                if parameter.get("required"):
                    name = parameter["name"]
                    values = {**QUESTION, "url": page}
                    assert name in values, f"{operation_id}: no value for {name}"
                    # The generator names a parameter `url` url_query (its own code uses url).
                    kwargs["url_query" if name == "url" else name] = values[name]
            if "requestBody" in operation:
                schema = operation["requestBody"]["content"]["application/json"]["schema"]
                name = schema["$ref"].rsplit("/", 1)[-1]
                model = getattr(models, name)
                body = {"items": [dict(QUESTION)]} if name == "BatchRequest" else dict(QUESTION)
                kwargs["body"] = model.from_dict(body)
            response = module.sync_detailed(client=client, **kwargs)
            assert response.status_code == 200, (operation_id, response.status_code, response.content)
            check_answer(operation_id, response.parsed)
            print(f"{method.upper()} {path} ({operation_id}): {type(response.parsed).__name__}")
            called += 1
    assert called > 0, "the spec has no operations"
    print(f"{called} operations called")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
