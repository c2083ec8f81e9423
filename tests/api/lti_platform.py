"""An LTI 1.3 platform for tests/api/lti.rs, written with PyJWT and cryptography only.

Usage: python3 lti_platform.py DIR. It makes its own RSA key and the tool's (written to
DIR/tool.pem, as an admin would make one with openssl), listens on 127.0.0.1 on a free port
and prints {"port": N} on one line. It plays the platform's side of the flow:

  GET  /jwks                 the platform's key set
  GET  /auth?...             the OIDC authorization endpoint: checks the tool's request and
                             answers {"id_token", "state", "redirect_uri"} (the form_post a
                             browser would carry), the launch described by lti_message_hint
                             (JSON: type "resource" or "deep", target, custom, tamper)
  POST /token                OAuth 2 client credentials with a client_assertion JWT, verified
                             against the tool's key set (GET {tool}/lti/jwks.json)
  POST /lineitems/1/scores   AGS: records a score posted with a token it issued (503 for a
                             userId starting "broken": a gradebook that is down)
  GET  /scores               the scores received
  POST /verify-deep-link     {"jwt"}: a deep-linking response verified against the tool's keys
  POST /setup                {"tool": "http://127.0.0.1:PORT"}
"""

import json
import secrets
import sys
import threading
import time
import urllib.parse
import urllib.request
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer

import jwt
from cryptography.hazmat.primitives import serialization
from cryptography.hazmat.primitives.asymmetric import rsa

CLIENT_ID = "bangbang"
DEPLOYMENT = "deployment-1"
LTI = "https://purl.imsglobal.org/spec/lti/claim/"


def new_key():
    return rsa.generate_private_key(public_exponent=65537, key_size=2048)


platform_key = new_key()
other_key = new_key()
tool_key = new_key()
state = {"tool": None, "scores": [], "tokens": set(), "issuer": None}
lock = threading.Lock()


def jwk_of(key, kid):
    jwk = json.loads(jwt.algorithms.RSAAlgorithm.to_jwk(key.public_key()))
    jwk.update({"kid": kid, "alg": "RS256", "use": "sig"})
    return jwk


def tool_keys():
    with urllib.request.urlopen(state["tool"] + "/lti/jwks.json", timeout=5) as response:
        keys = json.load(response)["keys"]
    return {key["kid"]: jwt.algorithms.RSAAlgorithm.from_jwk(json.dumps(key)) for key in keys}


def verify_tool_jwt(token, audience, issuer=None):
    kid = jwt.get_unverified_header(token)["kid"]
    key = tool_keys()[kid]
    return jwt.decode(token, key, algorithms=["RS256"], audience=audience, issuer=issuer)


def id_token(query, issuer, base):
    hint = json.loads(query.get("lti_message_hint", "{}"))
    tamper = hint.get("tamper", {})
    now = int(time.time())
    claims = {
        "iss": tamper.get("iss", issuer),
        "aud": tamper.get("aud", CLIENT_ID),
        "sub": query["login_hint"],
        "iat": now,
        "exp": now + tamper.get("exp", 300),
        "nonce": tamper.get("nonce", query["nonce"]),
        LTI + "version": "1.3.0",
        LTI + "deployment_id": tamper.get("deployment", DEPLOYMENT),
        LTI + "roles": ["http://purl.imsglobal.org/vocab/lis/v2/membership#Learner"],
    }
    if hint.get("type") == "deep":
        claims[LTI + "message_type"] = "LtiDeepLinkingRequest"
        claims["https://purl.imsglobal.org/spec/lti-dl/claim/deep_linking_settings"] = {
            "deep_link_return_url": base + "/deep-link-return",
            "accept_types": ["ltiResourceLink"],
            "data": "course-42-context",
        }
    else:
        claims[LTI + "message_type"] = "LtiResourceLinkRequest"
        claims[LTI + "resource_link"] = {"id": "link-1"}
        claims[LTI + "target_link_uri"] = hint.get("target", "")
        if "custom" in hint:
            claims[LTI + "custom"] = hint["custom"]
        claims["https://purl.imsglobal.org/spec/lti-ags/claim/endpoint"] = {
            "scope": ["https://purl.imsglobal.org/spec/lti-ags/scope/score"],
            "lineitem": base + "/lineitems/1",
        }
    key = other_key if tamper.get("key") == "other" else platform_key
    return jwt.encode(claims, key, algorithm="RS256", headers={"kid": "platform-1"})


class Handler(BaseHTTPRequestHandler):
    def log_message(self, *args):
        pass

    def answer(self, status, body):
        data = json.dumps(body).encode()
        self.send_response(status)
        self.send_header("content-type", "application/json")
        self.send_header("content-length", str(len(data)))
        self.end_headers()
        self.wfile.write(data)

    def body(self):
        return self.rfile.read(int(self.headers.get("content-length", 0))).decode()

    def do_GET(self):
        url = urllib.parse.urlsplit(self.path)
        base = "http://%s:%d" % self.server.server_address
        if url.path == "/jwks":
            return self.answer(200, {"keys": [jwk_of(platform_key, "platform-1")]})
        if url.path == "/scores":
            with lock:
                return self.answer(200, state["scores"])
        if url.path == "/auth":
            query = dict(urllib.parse.parse_qsl(url.query))
            expected = {"scope": "openid", "response_type": "id_token", "response_mode": "form_post",
                        "prompt": "none", "client_id": CLIENT_ID}
            wrong = {k: query.get(k) for k, v in expected.items() if query.get(k) != v}
            if wrong or not query.get("state") or not query.get("nonce") or not query.get("redirect_uri"):
                return self.answer(400, {"error": "invalid_request", "wrong": wrong})
            return self.answer(200, {"id_token": id_token(query, base, base), "state": query["state"],
                                     "redirect_uri": query["redirect_uri"]})
        self.answer(404, {"error": "not found"})

    def do_POST(self):
        base = "http://%s:%d" % self.server.server_address
        if self.path == "/setup":
            state["tool"] = json.loads(self.body())["tool"]
            return self.answer(200, {"issuer": base})
        if self.path == "/token":
            form = dict(urllib.parse.parse_qsl(self.body()))
            try:
                assert form["grant_type"] == "client_credentials"
                assert form["client_assertion_type"] == "urn:ietf:params:oauth:client-assertion-type:jwt-bearer"
                assert form["scope"] == "https://purl.imsglobal.org/spec/lti-ags/scope/score"
                claims = verify_tool_jwt(form["client_assertion"], audience=base + "/token", issuer=CLIENT_ID)
                assert claims["sub"] == CLIENT_ID and claims["jti"]
            except Exception as error:  # noqa: BLE001 - any fault is the client's
                return self.answer(401, {"error": "invalid_client", "why": repr(error)})
            token = secrets.token_hex(16)
            with lock:
                state["tokens"].add(token)
            return self.answer(200, {"access_token": token, "token_type": "Bearer", "expires_in": 3600})
        if self.path == "/lineitems/1/scores":
            token = self.headers.get("authorization", "").removeprefix("Bearer ")
            if token not in state["tokens"]:
                return self.answer(401, {"error": "unknown token"})
            if self.headers.get("content-type") != "application/vnd.ims.lis.v1.score+json":
                return self.answer(415, {"error": "content type"})
            score = json.loads(self.body())
            if score["userId"].startswith("broken"):
                # A gradebook that is down, for the test that a check survives it.
                return self.answer(503, {"error": "the gradebook is down"})
            with lock:
                state["scores"].append(score)
            return self.answer(200, {})
        if self.path == "/verify-deep-link":
            token = json.loads(self.body())["jwt"]
            try:
                claims = verify_tool_jwt(token, audience=base, issuer=CLIENT_ID)
            except Exception as error:  # noqa: BLE001
                return self.answer(400, {"error": repr(error)})
            return self.answer(200, claims)
        self.answer(404, {"error": "not found"})


def main():
    directory = sys.argv[1]
    pem = tool_key.private_bytes(serialization.Encoding.PEM, serialization.PrivateFormat.PKCS8,
                                 serialization.NoEncryption())
    with open(directory + "/tool.pem", "wb") as out:
        out.write(pem)
    server = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
    print(json.dumps({"port": server.server_address[1]}), flush=True)
    server.serve_forever()


if __name__ == "__main__":
    main()
