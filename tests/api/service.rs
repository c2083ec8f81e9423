//! The service around the API: health, spec, docs, CORS, compression, the page.

use crate::support::spawn_app;

#[tokio::test]
async fn healthz_answers_ok() {
    let app = spawn_app().await;
    let response = app.get("/healthz").await;
    assert_eq!(response.status(), 200);
    assert_eq!(response.text().await.unwrap(), "ok");
}

#[tokio::test]
async fn the_committed_spec_equals_the_served_one() {
    let app = spawn_app().await;
    let served: serde_json::Value = app.get_json("/openapi.json").await;
    let committed = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/openapi.yaml"))
        .expect("openapi.yaml is committed");
    let generated = bangbang::http::openapi_yaml().expect("the spec renders");
    assert!(
        committed == generated,
        "openapi.yaml is stale: regenerate it with `cargo run -- openapi > openapi.yaml`"
    );
    let from_yaml = bangbang::http::openapi();
    assert_eq!(served, serde_json::to_value(from_yaml).unwrap());
    for path in ["/solve", "/trajectory", "/healthz"] {
        assert!(served["paths"][path].is_object(), "{path} is documented");
    }
}

#[tokio::test]
async fn the_spec_states_the_parameter_table_the_parser_enforces() {
    use bangbang::http::contract::spec::Kind;
    use bangbang::http::models::operations;
    let app = spawn_app().await;
    let document = app.get_json("/openapi.json").await;
    for operation in operations() {
        // A figure's operation is a path with its file in it, asked for one of its files.
        let figure = operation.name.ends_with("figure");
        let (documented_path, path) = if figure {
            (
                format!("/{}/{{file}}", operation.name),
                format!("/{}/phase.svg", operation.name),
            )
        } else {
            (
                format!("/{}", operation.name),
                format!("/{}", operation.name),
            )
        };
        let get: Vec<serde_json::Value> = document["paths"][&documented_path]["get"]["parameters"]
            .as_array()
            .unwrap_or_else(|| panic!("{documented_path} GET has parameters"))
            .iter()
            .filter(|p| p["in"] == "query")
            .cloned()
            .collect();
        let post =
            &document["components"]["schemas"][format!("{}Request", capitalized(operation.name))];
        // A figure is asked by GET only: its parameters have no body schema to check.
        let has_body = !figure;
        let documented: Vec<_> = get
            .iter()
            .map(|p| p["name"].as_str().unwrap_or(""))
            .collect();
        let stated: Vec<_> = operation.names().collect();
        assert_eq!(documented, stated, "{path}: the same parameters, in order");
        for spec in operation.params {
            let query = get
                .iter()
                .find(|p| p["name"] == spec.name)
                .expect("documented");
            // A parameter listed per item in the query (one value per axis) is a property
            // of the body's list items.
            let holder = body_holder(post, spec.name);
            let body = &holder["properties"][spec.name];
            assert_eq!(query["required"], spec.required, "{path} {}", spec.name);
            let required_in_body = holder["required"]
                .as_array()
                .is_some_and(|names| names.iter().any(|n| n == spec.name));
            if has_body {
                assert_eq!(required_in_body, spec.required, "{path} {}", spec.name);
            }
            if let Kind::Number { min, max } = spec.kind {
                let schemas = if has_body {
                    vec![&query["schema"], body]
                } else {
                    vec![&query["schema"]]
                };
                for schema in schemas {
                    assert_eq!(
                        schema["minimum"].as_f64(),
                        Some(min),
                        "{path} {}",
                        spec.name
                    );
                    assert_eq!(
                        schema["maximum"].as_f64(),
                        Some(max),
                        "{path} {}",
                        spec.name
                    );
                }
                // Just past each end is refused, naming the parameter.
                for outside in [min - min.abs().max(1.0), max + max.abs().max(1.0)] {
                    // Every required parameter at 1, but the one under test.
                    let mut query = operation
                        .params
                        .iter()
                        .filter(|other| other.required)
                        .map(|other| format!("{}=1", other.name))
                        .collect::<Vec<_>>()
                        .join("&");
                    if spec.required {
                        query = query
                            .split('&')
                            .filter(|pair| !pair.starts_with(&format!("{}=", spec.name)))
                            .collect::<Vec<_>>()
                            .join("&");
                    }
                    if spec.name == "v_min" {
                        query.push_str("&v_max=1");
                    }
                    query.push_str(&format!("&{}={outside:e}", spec.name));
                    let response = app.get(&format!("{path}?{query}")).await;
                    assert_eq!(response.status(), 422, "{path}?{query}");
                    let problem: serde_json::Value = response.json().await.expect("JSON");
                    assert_eq!(problem["parameter"], spec.name, "{path}?{query}");
                }
            }
        }
    }
}

/// The body schema that holds `name`: the body itself, or the items of its list
/// property whose items have it.
fn body_holder<'a>(post: &'a serde_json::Value, name: &str) -> &'a serde_json::Value {
    if !post["properties"][name].is_null() {
        return post;
    }
    post["properties"]
        .as_object()
        .and_then(|properties| {
            properties
                .values()
                .map(|property| &property["items"])
                .find(|items| !items["properties"][name].is_null())
        })
        .unwrap_or(post)
}

/// The schema name's stem of an operation: `solve` → `Solve`, `jerk/solve` → `JerkSolve`.
fn capitalized(name: &str) -> String {
    name.split('/')
        .map(|part| {
            let mut chars = part.chars();
            chars
                .next()
                .map(|first| first.to_uppercase().chain(chars).collect::<String>())
                .unwrap_or_default()
        })
        .collect()
}

#[tokio::test]
async fn the_api_reference_states_every_operation_parameter_answer_and_schema_without_script() {
    let app = spawn_app().await;
    let response = app.get("/docs/").await;
    assert_eq!(response.status(), 200);
    assert_eq!(
        response.headers()["content-type"],
        "text/html; charset=utf-8"
    );
    let html = response.text().await.unwrap();
    assert!(!html.contains("<script"), "the reference needs no script");
    assert!(!html.contains("https://"), "no assets from elsewhere");
    assert!(
        html.contains("href=\"/docs/explorer/\""),
        "a link to the explorer"
    );
    let document = app.get_json("/openapi.json").await;
    let mut operations = 0;
    for (path, item) in document["paths"].as_object().expect("paths") {
        for (method, operation) in item.as_object().expect("a path item") {
            let id = operation["operationId"].as_str().expect("an operationId");
            // The operation's own section: from its heading to the next operation's.
            let start = html
                .find(&format!("<h3 id=\"op-{id}\">"))
                .unwrap_or_else(|| panic!("no section for {method} {path}"));
            let section = &html[start..];
            let section = &section[..section[1..]
                .find("<h3 ")
                .map_or(section.len(), |end| end + 1)];
            assert!(
                section.contains(&format!(
                    "{}</span> <code>{path}</code>",
                    method.to_uppercase()
                )),
                "{id}: {method} {path} in the heading"
            );
            for parameter in operation["parameters"].as_array().into_iter().flatten() {
                let name = parameter["name"].as_str().expect("a name");
                assert!(
                    section.contains(&format!("<dt><code>{name}</code>")),
                    "{id}: {name}"
                );
            }
            for status in operation["responses"]
                .as_object()
                .expect("responses")
                .keys()
            {
                assert!(
                    section.contains(&format!("<dt><code>{status}</code>")),
                    "{id}: {status}"
                );
            }
            if operation.get("requestBody").is_some() {
                assert!(section.contains("<h4>Request body</h4>"), "{id}: its body");
            }
            operations += 1;
        }
    }
    assert!(operations >= 17, "{operations} operations");
    for name in document["components"]["schemas"]
        .as_object()
        .expect("schemas")
        .keys()
    {
        assert!(
            html.contains(&format!("<h3 id=\"schema-{name}\">")),
            "schema {name}"
        );
    }
    // Ranges and defaults as the README's table states them.
    let samples = &html[html
        .find("<h3 id=\"op-trajectory_get\">")
        .expect("/trajectory")..];
    let samples = &samples[samples.find("<dt><code>samples</code>").expect("samples")..];
    let samples = &samples[..samples.find("</dd>").expect("its description")];
    assert!(samples.contains("from 2 to 10000"), "{samples}");
    assert!(samples.contains("default <code>200</code>"), "{samples}");
    assert!(html.contains("from -1e12 to 1e12"), "the start's range");
    assert_eq!(app.get("/docs/reference.css").await.status(), 200);
}

#[tokio::test]
async fn the_api_explorer_is_swagger_ui_served_offline() {
    let app = spawn_app().await;
    let response = app.get("/docs/explorer/").await;
    assert_eq!(response.status(), 200);
    let html = response.text().await.unwrap();
    assert!(html.contains("swagger"), "a Swagger UI page");
    assert!(!html.contains("https://"), "no assets from elsewhere");
    assert_eq!(app.get("/docs/swagger-ui-bundle.js").await.status(), 200);
    // The folder's bare name redirects to it (reqwest follows the redirect).
    let bare = app.get("/docs/explorer").await;
    assert_eq!(bare.status(), 200);
    assert_eq!(bare.url().path(), "/docs/explorer/");
}

#[tokio::test]
async fn the_explorer_reads_the_same_operations_and_schemas_as_openapi_3_0() {
    let app = spawn_app().await;
    let canonical = app.get_json("/openapi.json").await;
    let explorer = app.get_json("/docs/explorer/openapi.json").await;
    assert!(
        explorer["openapi"]
            .as_str()
            .is_some_and(|v| v.starts_with("3.0.")),
        "{}",
        explorer["openapi"]
    );
    let operations = |document: &serde_json::Value| -> Vec<(String, String, String)> {
        let mut all = Vec::new();
        for (path, item) in document["paths"].as_object().expect("paths") {
            for (method, operation) in item.as_object().expect("a path item") {
                let id = operation["operationId"].as_str().unwrap_or_default();
                all.push((path.clone(), method.clone(), id.to_owned()));
            }
        }
        all
    };
    assert_eq!(operations(&explorer), operations(&canonical));
    let names = |document: &serde_json::Value| -> Vec<String> {
        let schemas = document["components"]["schemas"].as_object();
        schemas.expect("schemas").keys().cloned().collect()
    };
    assert_eq!(names(&explorer), names(&canonical));
    // No 3.1 form is left (a list of types, a schema's list of examples), and every
    // reference names a schema of the document.
    let mut stack = vec![&explorer];
    let mut references = 0;
    while let Some(value) = stack.pop() {
        match value {
            serde_json::Value::Object(object) => {
                for (key, value) in object {
                    assert!(!(key == "type" && value.is_array()), "a list of types");
                    assert!(
                        !(key == "examples" && value.is_array()),
                        "a list of examples"
                    );
                    if key == "$ref" {
                        let name = value
                            .as_str()
                            .and_then(|r| r.strip_prefix("#/components/schemas/"));
                        let name = name.unwrap_or_else(|| panic!("a reference {value}"));
                        assert!(
                            explorer["components"]["schemas"][name].is_object(),
                            "{value}"
                        );
                        references += 1;
                    }
                    stack.push(value);
                }
            }
            serde_json::Value::Array(items) => stack.extend(items),
            _ => {}
        }
    }
    assert!(references > 10, "{references} references");
}

#[tokio::test]
async fn any_origin_may_call_the_api_without_credentials() {
    let app = spawn_app().await;
    let response = app
        .client
        .get(app.url("/solve?x0=1&v0=0&u_max=1"))
        .header("origin", "https://school.example")
        .send()
        .await
        .unwrap();
    assert_eq!(response.headers()["access-control-allow-origin"], "*");
    assert!(
        response
            .headers()
            .get("access-control-allow-credentials")
            .is_none()
    );
    let preflight = app
        .client
        .request(reqwest::Method::OPTIONS, app.url("/solve"))
        .header("origin", "https://school.example")
        .header("access-control-request-method", "POST")
        .header("access-control-request-headers", "content-type")
        .send()
        .await
        .unwrap();
    assert!(preflight.status().is_success());
    assert_eq!(preflight.headers()["access-control-allow-origin"], "*");
    assert!(preflight.headers().get("access-control-max-age").is_some());
}

#[tokio::test]
async fn responses_are_compressed_when_asked() {
    let app = spawn_app().await;
    for encoding in ["gzip", "br"] {
        let response = app
            .client
            .get(app.url("/trajectory?x0=8&v0=2&u_max=3&samples=1000"))
            .header("accept-encoding", encoding)
            .send()
            .await
            .unwrap();
        assert_eq!(response.status(), 200);
        assert_eq!(response.headers()["content-encoding"], encoding);
    }
}

#[tokio::test]
async fn the_page_is_served_at_the_root_with_an_etag() {
    let app = spawn_app().await;
    let response = app.get("/").await;
    assert_eq!(response.status(), 200);
    assert!(
        response.headers()["content-type"]
            .to_str()
            .unwrap()
            .starts_with("text/html")
    );
    let etag = response.headers()["etag"].to_str().unwrap().to_owned();
    let again = app
        .client
        .get(app.url("/"))
        .header("if-none-match", &etag)
        .send()
        .await
        .unwrap();
    assert_eq!(again.status(), 304);
}
