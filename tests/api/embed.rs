//! `/oembed` and the pages' oEmbed discovery links, read back with an HTML-attribute
//! and URL decoder of the test's own.

use crate::support::spawn_app;

/// The value of `name="..."` in a tag, with the HTML entities we may emit decoded.
fn attribute(tag: &str, name: &str) -> String {
    let start = tag
        .find(&format!(" {name}=\""))
        .unwrap_or_else(|| panic!("{name} in {tag}"))
        + name.len()
        + 3;
    let end = start + tag[start..].find('"').expect("a closing quote");
    tag[start..end]
        .replace("&quot;", "\"")
        .replace("&#39;", "'")
        .replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&amp;", "&")
}

fn query_pairs(url: &str) -> Vec<(String, String)> {
    let query = url.split_once('?').map_or("", |(_, query)| query);
    form_urlencoded::parse(query.as_bytes())
        .map(|(k, v)| (k.into_owned(), v.into_owned()))
        .collect()
}

#[tokio::test]
async fn oembed_answers_a_rich_iframe_of_the_embed_with_the_pages_parameters() {
    let app = spawn_app().await;
    let origin = format!("http://{}", app.address);
    let page = format!("{origin}/?x0=-4.5&v0=1&u_max=2&v_max=3");
    let query = form_urlencoded::Serializer::new(String::new())
        .append_pair("url", &page)
        .append_pair("format", "json")
        .finish();
    let body = app.get_json(&format!("/oembed?{query}")).await;
    assert_eq!(body["type"], "rich");
    assert_eq!(body["version"], "1.0");
    assert_eq!(body["provider_name"], "bangbang");
    assert!(body["title"].as_str().is_some_and(|t| !t.is_empty()));
    assert_eq!(
        (body["width"].clone(), body["height"].clone()),
        (800.into(), 600.into())
    );
    let html = body["html"].as_str().expect("html");
    assert!(
        html.starts_with("<iframe ") && html.ends_with("</iframe>"),
        "{html}"
    );
    let src = attribute(html, "src");
    assert!(src.starts_with(&format!("{origin}/embed?")), "{src}");
    assert_eq!(query_pairs(&src), query_pairs(&page));
    assert_eq!(attribute(html, "width"), "800");
    assert_eq!(attribute(html, "height"), "600");
    // The iframe's address serves the embed.
    let embed = app.get(&src.replace(&origin, "")).await;
    assert_eq!(embed.status(), 200);
}

#[tokio::test]
async fn oembed_fits_the_consumers_maximum_size() {
    let app = spawn_app().await;
    let url = format!("http://{}/embed", app.address);
    let body = app
        .get_json(&format!("/oembed?url={url}&maxwidth=480&maxheight=2000"))
        .await;
    assert_eq!(
        (body["width"].clone(), body["height"].clone()),
        (480.into(), 600.into())
    );
    let html = body["html"].as_str().expect("html");
    assert_eq!(attribute(html, "width"), "480");
}

#[tokio::test]
async fn a_hostile_query_in_the_url_stays_inside_the_src_attribute() {
    let app = spawn_app().await;
    let page = format!(
        "http://{}/?x0=1\"><script>alert(1)</script>&v0=' onload='x",
        app.address
    );
    let query = form_urlencoded::Serializer::new(String::new())
        .append_pair("url", &page)
        .finish();
    let body = app.get_json(&format!("/oembed?{query}")).await;
    let html = body["html"].as_str().expect("html");
    assert!(!html.contains("<script"), "{html}");
    assert_eq!(
        html.matches('"').count(),
        12,
        "six attributes, each quoted once: {html}"
    );
    let src = attribute(html, "src");
    assert_eq!(query_pairs(&src), query_pairs(&page));
}

#[tokio::test]
async fn a_url_that_is_not_this_servers_page_is_404_and_a_format_other_than_json_or_xml_is_422() {
    let app = spawn_app().await;
    let here = app.address;
    for url in [
        "http://elsewhere.example/?x0=1".to_owned(),
        format!("http://{here}/docs"),
        format!("http://{here}.evil.example/"),
        "/?x0=1".to_owned(),
    ] {
        let query = form_urlencoded::Serializer::new(String::new())
            .append_pair("url", &url)
            .finish();
        app.get_problem(&format!("/oembed?{query}"), 404, Some("url"))
            .await;
    }
    let url = format!("http://{here}/");
    app.get_problem(
        &format!("/oembed?url={url}&format=yaml"),
        422,
        Some("format"),
    )
    .await;
    app.get_problem("/oembed", 422, Some("url")).await;
    app.get_problem(
        &format!("/oembed?url={url}&maxwidth=0"),
        422,
        Some("maxwidth"),
    )
    .await;
}

/// The page names no model itself: each model's parts (its switch link, lede, sections and
/// curl lines) come from its own file, `static/models/<key>.html`, in the registry's order.
#[tokio::test]
async fn the_page_holds_every_models_own_parts_in_the_registrys_order() {
    let app = spawn_app().await;
    for path in ["/", "/index.html", "/?model=crane"] {
        let response = app.get(path).await;
        assert_eq!(response.status(), 200, "{path}");
        let html = response.text().await.expect("a page");
        assert!(!html.contains("<!-- models:"), "{path}: a marker is left");
        assert!(
            !html.contains("<!-- part:"),
            "{path}: a part's heading is left"
        );
        let at = |needle: &str| {
            html.find(needle)
                .unwrap_or_else(|| panic!("{path}: no {needle}"))
        };
        for part in ["theory", "examples", "faq", "applications"] {
            let ids = ["jerk", "oscillator", "crane", "axes"]
                .map(|key| at(&format!("<section id=\"{key}-{part}\" data-for=\"{key}\"")));
            assert!(
                ids.is_sorted(),
                "{path}: the {part} sections in order: {ids:?}"
            );
        }
        // Each part where index.html asks for it: the switch in the headline, the ledes
        // before the double integrator's how-to, the curl lines in the API section.
        assert!(
            at("href=\"/?model=crane\"") < at("id=\"simulator\""),
            "{path}"
        );
        assert!(
            at("class=\"lede\" data-for=\"jerk\"") < at("id=\"how-to\""),
            "{path}"
        );
        assert!(
            at("class=\"code\" data-for=\"oscillator\"") > at("id=\"api\""),
            "{path}"
        );
    }
}

#[tokio::test]
async fn each_page_links_its_own_absolute_oembed_address() {
    let app = spawn_app().await;
    for path in ["/?x0=3&v0=-1&u_max=2", "/embed?x0=3&v0=-1&u_max=2", "/"] {
        let response = app.get(path).await;
        assert_eq!(response.status(), 200);
        let html = response.text().await.expect("a page");
        let head = &html[..html.find("</head>").expect("a head")];
        let start = head
            .find("<link rel=\"alternate\" type=\"application/json+oembed\"")
            .unwrap_or_else(|| panic!("{path}: no discovery link"));
        let tag = &head[start..start + head[start..].find('>').expect("tag end")];
        let href = attribute(tag, "href");
        assert!(
            href.starts_with(&format!("http://{}/oembed?", app.address)),
            "{href}"
        );
        let pairs = query_pairs(&href);
        assert!(pairs.contains(&("format".to_owned(), "json".to_owned())));
        let url = &pairs.iter().find(|(k, _)| k == "url").expect("a url").1;
        assert_eq!(url, &format!("http://{}{path}", app.address));
        // Following it gives the embed.
        let body = app
            .get_json(&href.replace(&format!("http://{}", app.address), ""))
            .await;
        assert_eq!(body["type"], "rich");
    }
}

#[tokio::test]
async fn the_embed_is_at_the_scheme_and_host_the_page_url_names() {
    let app = spawn_app().await;
    for (host, url) in [
        ("school.example", "https://school.example/?x0=2"),
        (
            "school.example:8443",
            "http://SCHOOL.example:8443/embed?x0=2",
        ),
        ("127.0.0.1:9", "http://127.0.0.1:9/"),
    ] {
        let query = form_urlencoded::Serializer::new(String::new())
            .append_pair("url", url)
            .finish();
        let response = app
            .client
            .get(app.url(&format!("/oembed?{query}")))
            .header("host", host)
            .send()
            .await
            .expect("an answer");
        assert_eq!(response.status(), 200, "{host} {url}");
        let body: serde_json::Value = response.json().await.expect("JSON");
        let src = attribute(body["html"].as_str().expect("html"), "src");
        let scheme = url.split("://").next().unwrap_or_default();
        assert!(
            src.starts_with(&format!("{scheme}://{}/embed", host.to_ascii_lowercase())),
            "{url}: {src}"
        );
        assert_eq!(query_pairs(&src), query_pairs(url));
    }
}

#[tokio::test]
async fn the_embed_tells_crawlers_it_is_no_search_result_and_stays_embeddable() {
    let app = spawn_app().await;
    let robots = |html: &str| {
        let head = &html[..html.find("</head>").expect("a head")];
        head.contains("<meta name=\"robots\" content=\"noindex\">")
    };
    let embed = app.get("/embed?x0=8&v0=2&u_max=3").await;
    assert_eq!(embed.status(), 200);
    // Framing is the CSP's frame-ancestors (any site by default), not X-Frame-Options.
    assert!(embed.headers().get("x-frame-options").is_none());
    let csp = embed.headers()["content-security-policy"]
        .to_str()
        .unwrap()
        .to_owned();
    assert!(csp.ends_with("frame-ancestors *"), "{csp}");
    assert!(robots(&embed.text().await.unwrap()), "/embed is noindex");
    let page = app.get("/?x0=8&v0=2&u_max=3").await;
    assert!(
        !robots(&page.text().await.unwrap()),
        "the page is a search result"
    );
}
