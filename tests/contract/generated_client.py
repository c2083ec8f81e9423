"""Calls every operation of the spec through a client that openapi-python-client
generated from it (run by tests/spec_tools.rs).

Usage: python3 generated_client.py SPEC BASE_URL, with the generated package
`bangbang_client` on PYTHONPATH. Every operation is asked with the documented examples
of its required parameters (a POST with those of its GET form, a batch with one such
item); `/oembed`'s page address is this server's `/embed`. Prints one line per
operation; exits non-zero on the first operation that fails or that it cannot ask.
"""

import importlib
import inspect
import math
import sys

import yaml

import bangbang_client
from bangbang_client import models


def t_final(x0, v0, u_max):
    """The time-optimal t_final to the origin under |u| <= u_max, worked by hand: with
    s = sign(x0 + v0|v0| / (2 u_max)) and r = sqrt(s u_max x0 + v0^2 / 2), it is
    (s v0 + 2 r) / u_max (off the switching curve)."""
    s = math.copysign(1.0, x0 + v0 * abs(v0) / (2 * u_max))
    r = math.sqrt(s * u_max * x0 + v0 * v0 / 2)
    return (s * v0 + 2 * r) / u_max


# The crane takes exactly one of length and omega, neither required on its own: the
# client gives length, with its example; an exercise's problem takes e with seed (or a
# learner, or a session): the client gives e and seed; the many axes take a_max or j_max
# (second or third order): the client gives a_max.
ONE_OF = {"length", "e", "seed", "ranges", "fixed", "a_max"}


def schema_example(prop):
    """A property's own example (`example`, or the first of `examples`)."""
    return prop.get("example", (prop.get("examples") or [None])[0])


def example_of(parameter):
    schema = parameter.get("schema", {})
    if "enum" in schema and parameter.get("in") == "path":
        return schema["enum"][0]
    example = parameter.get("example", schema.get("example"))
    # A list's example is one value for every item (every axis): a list of one.
    if schema.get("type") == "array" and example is not None and not isinstance(example, list):
        return [example]
    return example


def examples_of(operation):
    return {
        parameter["name"]: example_of(parameter)
        for parameter in operation.get("parameters", [])
        if parameter.get("required") or parameter["name"] in ONE_OF
    }


def schema_of(spec, ref):
    return spec["components"]["schemas"][ref.rsplit("/", 1)[-1]]


def build(spec, schema, examples):
    """A value of an object schema from its required properties' examples."""
    value = {}
    for name in schema.get("required", []):
        prop = schema["properties"][name]
        if prop.get("type") == "array" and "$ref" in prop.get("items", {}):
            value[name] = [build(spec, schema_of(spec, prop["items"]["$ref"]), examples)]
        elif prop.get("type") == "array" and prop.get("items", {}).get("type") == "object":
            # A list of objects (the many axes): one, from its own schema's examples.
            value[name] = [build(spec, prop["items"], {})]
        elif prop.get("type") == "array" and name == "items":
            # A batch's items are any values (each is checked on its own): ask one /solve body.
            value[name] = [build(spec, schema_of(spec, "#/components/schemas/SolveRequest"), examples)]
        else:
            # A body of its own (no GET twin) documents its examples in its schema.
            example = examples.get(name, schema_example(prop))
            assert example is not None, f"no example for {name}"
            value[name] = example
    for name in ONE_OF & set(schema.get("properties", {})):
        example = examples.get(name, schema_example(schema["properties"][name]))
        if example is not None:
            value[name] = example
    return value


def check_answer(operation_id, parsed, asked):
    """What the answers about the solver's worked example must say."""
    if operation_id == "healthz":
        assert parsed == "ok", parsed
        return
    assert parsed is not None and not isinstance(parsed, models.Problem), parsed
    if operation_id in ("solve_get", "solve_post", "trajectory_get", "trajectory_post", "solve_batch"):
        expected = t_final(asked["x0"], asked["v0"], asked["u_max"])
        if isinstance(parsed, models.Solution):
            got = parsed.t_final
        elif isinstance(parsed, models.Trajectory):
            got = parsed.t[-1]
        else:
            got = parsed.results[0].solution.t_final
        assert math.isclose(got, expected, rel_tol=1e-12), (operation_id, got, expected)
    if operation_id in ("compare_get", "compare_post"):
        expected = t_final(asked["x0"], asked["v0"], asked["u_max"])
        assert math.isclose(parsed.t_min, expected, rel_tol=1e-12), (operation_id, parsed.t_min)
        schedules = parsed.schedules
        for schedule in (schedules.time_optimal, schedules.min_fuel, schedules.min_energy):
            assert schedule.t[-1] == asked["duration"], (operation_id, schedule.t[-1])
            assert schedule.x[-1] == 0 and schedule.v[-1] == 0, (operation_id, schedule.x[-1])


def main(spec_path, base_url):
    with open(spec_path, encoding="utf-8") as spec_file:
        spec = yaml.safe_load(spec_file)
    client = bangbang_client.Client(base_url=base_url, raise_on_unexpected_status=True)
    lenient = bangbang_client.Client(base_url=base_url, raise_on_unexpected_status=False)
    paths = spec["paths"]
    called = 0
    for path, item in paths.items():
        for method, operation in item.items():
            if method not in ("get", "post"):
                continue
            operation_id = operation["operationId"]
            tag = operation["tags"][0]
            module = importlib.import_module(f"bangbang_client.api.{tag}.{operation_id}")
            # A POST takes what its GET form takes; a batch, items of /solve.
            twin = paths.get(path, {}).get("get") or paths.get(path.rsplit("/", 1)[0], {}).get("get", {})
            examples = examples_of(twin)
            # The generator renames some parameters (`url` to `url_query`, `format` to
            # `format_`): find each under its Python name.
            python_names = inspect.signature(module.sync_detailed).parameters
            kwargs, asked = {}, {}
            for name, example in examples_of(operation).items():
                if name == "url" and example is None:
                    example = f"{base_url}/embed"
                (python_name,) = [p for p in python_names if p == name or p.startswith(f"{name}_")]
                kwargs[python_name] = asked[name] = example
            if "requestBody" in operation:
                schema_ref = operation["requestBody"]["content"]["application/json"]["schema"]["$ref"]
                media = operation["requestBody"]["content"]["application/json"]
                # A body of its own (no GET twin) may document a whole example.
                body = media.get("example") or build(spec, schema_of(spec, schema_ref), examples)
                model = getattr(models, schema_ref.rsplit("/", 1)[-1])
                kwargs["body"] = model.from_dict(body)
                asked = body["items"][0] if "items" in body else body
            # An image (or a zip) answer is bytes the client has no model for: its status
            # is checked, its content type too.
            content = operation["responses"]["200"].get("content", {})
            images = [kind for kind in content if kind.startswith("image/") or kind == "application/zip"]
            response = module.sync_detailed(client=lenient if images else client, **kwargs)
            if images:
                assert response.status_code == 200, (operation_id, response.status_code)
                assert response.headers["content-type"] in images, response.headers
                print(f"{method.upper()} {path} ({operation_id}): {response.headers['content-type']} bytes")
                called += 1
                continue
            assert response.status_code == 200, (operation_id, response.status_code, response.content)
            check_answer(operation_id, response.parsed, asked)
            print(f"{method.upper()} {path} ({operation_id}): {type(response.parsed).__name__}")
            called += 1
    assert called > 0, "the spec has no operations"
    print(f"{called} operations called")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
