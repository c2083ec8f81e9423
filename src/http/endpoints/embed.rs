//! Embedding the page in other sites: oEmbed (`/oembed`), and the pages `/` and
//! `/embed` served with their oEmbed discovery link.
//!
//! oEmbed (<https://oembed.com>) lets a site that is given a page's address ask how to
//! embed it: `/oembed?url=…` answers a `rich` object whose `html` is an `<iframe>` of
//! `/embed` with the page's query parameters, at the url's own scheme and host (which
//! must be the request's `Host`), so the answer is a function of the query alone, as
//! the caches of GET answers need. The pages' discovery links are built from the
//! request's `Host` (and `X-Forwarded-Proto: https` behind a TLS proxy).

use crate::http::contract::error::{ApiError, ProblemBody, ProblemKind};
use crate::http::contract::params::{FromParams, FromQuery, Params};
use crate::http::contract::response::{documented_by_spec, json_response};
use crate::http::contract::spec::{self, Kind, Operation, Spec};
use crate::http::endpoints::figure::{self, Preview};
use crate::http::models::MODELS;
use axum::http::{HeaderMap, HeaderValue, Uri, header};
use axum::response::{IntoResponse, Response};
use serde::Serialize;
use std::hash::{Hash, Hasher};
use utoipa::ToSchema;
use utoipa_axum::router::OpenApiRouter;
use utoipa_axum::routes;

/// The embed's size when the consumer sets no maximum: what `/embed` is laid out for.
pub const WIDTH: u64 = 800;
pub const HEIGHT: u64 = 600;

/// What the embed is called (the iframe's `title`, for screen readers, and oEmbed's).
const TITLE: &str = "Time-optimal control of the double integrator";

static URL: Spec = Spec {
    name: "url",
    kind: Kind::Text { max_len: 4096 },
    required: true,
    default: None,
    absent: None,
    unit: "",
    description: "The address of this server's page (`/`) or embed (`/embed`), with its query parameters.",
    example: None,
    slider: None,
};

static FORMAT: Spec = Spec {
    name: "format",
    kind: Kind::Choice(&["json", "xml"]),
    required: false,
    default: Some(spec::DefaultValue::Choice("json")),
    absent: None,
    description: "json or xml, as oEmbed 1.0 describes them.",
    ..URL
};

static MAXWIDTH: Spec = Spec {
    name: "maxwidth",
    kind: Kind::Count {
        min: 1,
        max: 100_000,
    },
    required: false,
    default: None,
    absent: Some("800"),
    unit: "px",
    description: "The widest embed the consumer can show (px).",
    ..URL
};

static MAXHEIGHT: Spec = Spec {
    name: "maxheight",
    absent: Some("600"),
    description: "The tallest embed the consumer can show (px).",
    ..MAXWIDTH
};

static OEMBED: Operation = Operation {
    name: "oembed",
    params: &[&URL, &FORMAT, &MAXWIDTH, &MAXHEIGHT],
};

pub fn router() -> OpenApiRouter {
    OpenApiRouter::new().routes(routes!(oembed))
}

/// The parameters of `/oembed`.
#[derive(Debug)]
pub struct OembedRequest {
    url: String,
    xml: bool,
    max_width: Option<u64>,
    max_height: Option<u64>,
}

impl FromParams for OembedRequest {
    const OPERATION: &'static Operation = &OEMBED;
    fn from_params(params: &mut Params) -> Result<OembedRequest, ApiError> {
        let url = params.optional_text(&URL)?.ok_or_else(|| {
            ApiError::parameter(
                ProblemKind::MissingParameter,
                URL.name,
                "url is required: the address of this server's page or embed",
            )
        })?;
        Ok(OembedRequest {
            url,
            xml: params.choice_or_default(&FORMAT)? == "xml",
            max_width: params.optional_count(&MAXWIDTH)?,
            max_height: params.optional_count(&MAXHEIGHT)?,
        })
    }
}
documented_by_spec!(OembedRequest, "OembedRequest");

/// An oEmbed 1.0 `rich` response.
#[derive(Debug, Serialize, ToSchema)]
#[schema(as = Oembed)]
pub struct OembedBody {
    /// Always `rich`: the embed is HTML.
    r#type: &'static str,
    /// Always `1.0`.
    version: &'static str,
    title: &'static str,
    provider_name: &'static str,
    provider_url: String,
    /// An `<iframe>` of `/embed` with the page's query parameters.
    html: String,
    /// The iframe's width (px): 800, or less to fit maxwidth.
    width: u64,
    /// The iframe's height (px): 600, or less to fit maxheight.
    height: u64,
    /// The page's phase plane as a PNG (`/figure/phase.png` with its parameters),
    /// 1200×630 or less to fit maxwidth and maxheight; absent when the page's problem
    /// has no answer.
    #[serde(skip_serializing_if = "Option::is_none")]
    thumbnail_url: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    thumbnail_width: Option<u64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    thumbnail_height: Option<u64>,
}

impl OembedBody {
    /// The same fields as oEmbed's XML form: `<oembed>` with one element a field, in
    /// the order of the JSON, text escaped.
    fn xml(&self) -> String {
        let mut fields = vec![
            ("type", self.r#type.to_owned()),
            ("version", self.version.to_owned()),
            ("title", self.title.to_owned()),
            ("provider_name", self.provider_name.to_owned()),
            ("provider_url", self.provider_url.clone()),
            ("html", self.html.clone()),
            ("width", self.width.to_string()),
            ("height", self.height.to_string()),
        ];
        if let (Some(url), Some(width), Some(height)) = (
            &self.thumbnail_url,
            self.thumbnail_width,
            self.thumbnail_height,
        ) {
            fields.push(("thumbnail_url", url.clone()));
            fields.push(("thumbnail_width", width.to_string()));
            fields.push(("thumbnail_height", height.to_string()));
        }
        let mut out = String::from(
            "<?xml version=\"1.0\" encoding=\"utf-8\" standalone=\"yes\"?>\n<oembed>\n",
        );
        for (name, value) in fields {
            out.push_str(&format!(
                "  <{name}>{}</{name}>\n",
                escape_attribute(&value)
            ));
        }
        out.push_str("</oembed>\n");
        out
    }
}

/// oEmbed for a page.
///
/// How to embed a page of this server: an `<iframe>` of `/embed` with the same query
/// parameters (oEmbed 1.0, `rich`), and a thumbnail, the page's phase plane as a PNG.
/// `format=xml` answers the same fields as oEmbed's XML. A `url` that is not this
/// server's `/` or `/embed` is 404, as oEmbed says.
#[utoipa::path(
    get,
    path = "/oembed",
    tag = "embedding",
    params(OembedRequest),
    responses(
        (status = 200, description = "The embed", content(
            (OembedBody = "application/json"),
            (String = "text/xml", example = "<?xml version=\"1.0\" encoding=\"utf-8\" standalone=\"yes\"?>\n<oembed>\n  <type>rich</type>\n  <version>1.0</version>\n</oembed>\n")
        )),
        (status = 404, description = "The url is not a page of this server", body = ProblemBody, content_type = "application/problem+json"),
    )
)]
async fn oembed(
    uri: Uri,
    headers: HeaderMap,
    FromQuery(request): FromQuery<OembedRequest>,
) -> Result<Response, ApiError> {
    let host = origin(&uri, &headers).ok_or_else(|| {
        ApiError::new(
            ProblemKind::MalformedRequest,
            "the request names no host (Host header), so no address can be built",
        )
    })?;
    let (origin, query) = page_address(&request.url, &host).ok_or_else(|| {
        ApiError::parameter(
            ProblemKind::NotFound,
            URL.name,
            format!(
                "url must be this server's page, {host}/ or {host}/embed, with its query parameters"
            ),
        )
    })?;
    let width = request.max_width.map_or(WIDTH, |max| max.min(WIDTH));
    let height = request.max_height.map_or(HEIGHT, |max| max.min(HEIGHT));
    let src = if query.is_empty() {
        format!("{origin}/embed")
    } else {
        format!("{origin}/embed?{query}")
    };
    let html = format!(
        "<iframe src=\"{}\" width=\"{width}\" height=\"{height}\" title=\"{}\" \
         style=\"border:0\" loading=\"lazy\"></iframe>",
        escape_attribute(&src),
        escape_attribute(TITLE),
    );
    let thumbnail = figure::preview(
        &query,
        request.max_width.unwrap_or(u64::MAX),
        request.max_height.unwrap_or(u64::MAX),
    );
    let body = OembedBody {
        r#type: "rich",
        version: "1.0",
        title: TITLE,
        provider_name: "bangbang",
        provider_url: format!("{origin}/"),
        html,
        width,
        height,
        thumbnail_url: thumbnail
            .as_ref()
            .map(|preview| format!("{origin}{}", preview.image)),
        thumbnail_width: thumbnail.as_ref().map(|preview| preview.width),
        thumbnail_height: thumbnail.as_ref().map(|preview| preview.height),
    };
    if request.xml {
        return Ok((
            [(
                header::CONTENT_TYPE,
                HeaderValue::from_static("text/xml; charset=utf-8"),
            )],
            body.xml(),
        )
            .into_response());
    }
    Ok(json_response(&body))
}

/// `scheme://host[:port]` as the client reached this server, when the request names
/// a host made only of the characters a host may hold.
pub(crate) fn origin(uri: &Uri, headers: &HeaderMap) -> Option<String> {
    let host = headers
        .get(header::HOST)
        .and_then(|value| value.to_str().ok())
        .or_else(|| uri.authority().map(|authority| authority.as_str()))?;
    let valid = !host.is_empty()
        && host
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || ".-:[]_".contains(c));
    let https = headers
        .get("x-forwarded-proto")
        .and_then(|value| value.to_str().ok())
        .is_some_and(|proto| proto.trim().eq_ignore_ascii_case("https"));
    let scheme = if https { "https" } else { "http" };
    valid.then(|| format!("{scheme}://{}", host.to_ascii_lowercase()))
}

/// The origin (`scheme://host`) and the re-encoded query of `url`, when `url` is a page
/// or the embed of the server at `host` (`scheme://host` as the request reached it);
/// `None` otherwise. Either scheme is taken: a proxy may end TLS. The answer is built
/// from the url alone (its host checked against the request's), so it is a pure
/// function of the query, as the caches of GET answers assume.
fn page_address(url: &str, host: &str) -> Option<(String, String)> {
    let host = host.split_once("://").map_or(host, |(_, host)| host);
    let (scheme, rest) = if let Some(rest) = url.strip_prefix("https://") {
        ("https", rest)
    } else {
        ("http", url.strip_prefix("http://")?)
    };
    let end = rest.find(['/', '?', '#']).unwrap_or(rest.len());
    let (authority, rest) = rest.split_at(end);
    if !authority.eq_ignore_ascii_case(host) {
        return None;
    }
    let rest = rest.split('#').next().unwrap_or("");
    let (path, query) = rest.split_once('?').unwrap_or((rest, ""));
    if !matches!(path, "" | "/" | "/index.html" | "/embed") {
        return None;
    }
    // Re-encoding leaves nothing of the client's text that could end the attribute.
    let mut serializer = form_urlencoded::Serializer::new(String::new());
    for (name, value) in form_urlencoded::parse(query.as_bytes()) {
        serializer.append_pair(&name, &value);
    }
    let origin = format!("{scheme}://{}", authority.to_ascii_lowercase());
    Some((origin, serializer.finish()))
}

/// Text made safe inside a double-quoted HTML attribute.
pub(crate) fn escape_attribute(text: &str) -> String {
    let mut out = String::with_capacity(text.len() + 16);
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            c => out.push(c),
        }
    }
    out
}

/// The Open Graph and Twitter card tags of a page: its title, the headline numbers,
/// and its phase plane as a 1200×630 PNG; without the image and the numbers when the
/// page's problem has no answer.
fn preview_tags(origin: &str, query: &str) -> String {
    let mut tags = vec![
        ("property", "og:type", "website".to_owned()),
        ("property", "og:title", TITLE.to_owned()),
        ("property", "og:site_name", "bangbang".to_owned()),
    ];
    match figure::preview(query, figure::PREVIEW_WIDTH, figure::PREVIEW_HEIGHT) {
        Some(Preview {
            image,
            width,
            height,
            headline,
            description,
        }) => {
            let headline = headline.replace("t_final", "Minimum time");
            tags.push(("property", "og:description", format!("{headline}.")));
            tags.push(("property", "og:image", format!("{origin}{image}")));
            tags.push(("property", "og:image:type", "image/png".to_owned()));
            tags.push(("property", "og:image:width", width.to_string()));
            tags.push(("property", "og:image:height", height.to_string()));
            tags.push(("property", "og:image:alt", description));
            tags.push(("name", "twitter:card", "summary_large_image".to_owned()));
        }
        None => {
            tags.push((
                "property",
                "og:description",
                "The fastest way to bring a mass to rest, computed exactly.".to_owned(),
            ));
            tags.push(("name", "twitter:card", "summary".to_owned()));
        }
    }
    tags.iter()
        .map(|(key, name, content)| {
            format!(
                "<meta {key}=\"{name}\" content=\"{}\">\n",
                escape_attribute(content)
            )
        })
        .collect()
}

/// Where a page file takes the models' parts: `<!-- models: NAME -->`.
const MODEL_PARTS: &str = "<!-- models: ";
/// What opens a part in a model's own file, `models/<page_key>.html`: `<!-- part: NAME -->`.
const PART: &str = "<!-- part: ";

/// `page` with each `<!-- models: NAME -->` replaced by part NAME of every model's own
/// file (`files`, in the registry's order), so that a model's theory, examples and
/// address lines are its own file and the page names no model. A model without the part
/// adds nothing.
fn with_model_parts(page: &str, files: &[String]) -> String {
    let part = |file: &str, name: &str| -> Option<String> {
        file.split(PART).skip(1).find_map(|chunk| {
            let (part_name, body) = chunk.split_once(" -->")?;
            (part_name == name).then(|| body.trim_matches('\n').to_owned())
        })
    };
    let mut out = String::with_capacity(page.len() + files.iter().map(String::len).sum::<usize>());
    let mut rest = page;
    while let Some((before, after)) = rest.split_once(MODEL_PARTS) {
        let Some((name, after)) = after.split_once(" -->") else {
            break;
        };
        out.push_str(before);
        let parts: Vec<String> = files.iter().filter_map(|file| part(file, name)).collect();
        out.push_str(&parts.join("\n"));
        rest = after;
    }
    out.push_str(rest);
    out
}

/// `/` and `/embed`: the page files with the oEmbed discovery link for this very
/// address in their head (absolute, as oEmbed requires), and each model's parts from its
/// own file ([`with_model_parts`]), revalidated like the other files (`no-cache` and a
/// strong ETag of what is sent; [`crate::http::middleware::cache`] answers
/// `If-None-Match`).
pub async fn page(uri: Uri, headers: HeaderMap) -> Response {
    let name = if uri.path() == "/embed" {
        "embed.html"
    } else {
        "index.html"
    };
    let Some(file) = super::assets::embedded_file(name) else {
        return ApiError::new(
            ProblemKind::NotFound,
            format!("no resource at {}", uri.path()),
        )
        .into_response();
    };
    let link = origin(&uri, &headers).map(|origin| {
        let page_url = format!(
            "{origin}{}",
            uri.path_and_query().map_or("/", |pq| pq.as_str())
        );
        let href = format!(
            "{origin}/oembed?{}",
            form_urlencoded::Serializer::new(String::new())
                .append_pair("url", &page_url)
                .append_pair("format", "json")
                .finish()
        );
        format!(
            "<link rel=\"alternate\" type=\"application/json+oembed\" href=\"{}\" title=\"{}\">\n",
            escape_attribute(&href),
            escape_attribute(TITLE)
        )
    });
    let link = link.map(|link| {
        let query = uri.query().unwrap_or("");
        let origin = origin(&uri, &headers).unwrap_or_default();
        format!("{link}{}", preview_tags(&origin, query))
    });
    let model_files: Vec<_> = MODELS
        .iter()
        .filter_map(|model| {
            super::assets::embedded_file(&format!("models/{}.html", model.page_key))
        })
        .collect();
    let model_texts: Vec<String> = model_files
        .iter()
        .map(|file| String::from_utf8_lossy(&file.data).into_owned())
        .collect();
    let text = with_model_parts(&String::from_utf8_lossy(&file.data), &model_texts);
    let body = match (&link, text.find("</head>")) {
        (Some(link), Some(at)) => format!("{}{link}{}", &text[..at], &text[at..]),
        _ => text,
    };
    let mut hasher = std::collections::hash_map::DefaultHasher::new();
    file.metadata.sha256_hash().hash(&mut hasher);
    for model_file in &model_files {
        model_file.metadata.sha256_hash().hash(&mut hasher);
    }
    link.hash(&mut hasher);
    let etag = HeaderValue::from_str(&format!("\"page-{:016x}\"", hasher.finish()))
        .unwrap_or(HeaderValue::from_static("\"0\""));
    let cache = HeaderValue::from_static("no-cache");
    (
        [
            (
                header::CONTENT_TYPE,
                HeaderValue::from_static("text/html; charset=utf-8"),
            ),
            (header::ETAG, etag),
            (header::CACHE_CONTROL, cache),
        ],
        body,
    )
        .into_response()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_marker_takes_that_part_of_every_model_in_order() {
        let files = [
            "<!-- note -->\n<!-- part: lede -->\n<p>one</p>\n<!-- part: api -->\n<pre>1</pre>\n"
                .to_owned(),
            "<!-- part: lede -->\n<p>two</p>\n".to_owned(),
        ];
        let page =
            "<main><!-- models: lede --><hr><!-- models: api --><!-- models: none --></main>";
        assert_eq!(
            with_model_parts(page, &files),
            "<main><p>one</p>\n<p>two</p><hr><pre>1</pre></main>"
        );
        let unclosed = "<p>a</p><!-- models: lede";
        assert_eq!(with_model_parts(unclosed, &files), unclosed);
    }

    #[test]
    fn only_this_servers_pages_have_a_query() {
        let origin = "http://school.example:8080";
        let address = |origin: &str, query: &str| Some((origin.to_owned(), query.to_owned()));
        assert_eq!(
            page_address("http://school.example:8080/?x0=1&v0=2", origin),
            address(origin, "x0=1&v0=2")
        );
        assert_eq!(
            page_address("https://SCHOOL.example:8080/embed", origin),
            address("https://school.example:8080", "")
        );
        for url in [
            "http://other.example:8080/?x0=1",
            "http://school.example/?x0=1",
            "http://school.example:8080/docs",
            "http://school.example:8080.evil.example/",
            "/?x0=1",
            "ftp://school.example:8080/",
        ] {
            assert_eq!(page_address(url, origin), None, "{url}");
        }
    }

    #[test]
    fn a_query_cannot_break_out_of_the_attribute() {
        let (_, query) = page_address(
            "http://h/?x0=1\"><script>alert(1)</script>&v0='",
            "http://h",
        )
        .unwrap_or_default();
        let html = escape_attribute(&format!("http://h/embed?{query}"));
        for forbidden in ['"', '<', '>', '\''] {
            assert!(!html.contains(forbidden), "{html}");
        }
    }
}
