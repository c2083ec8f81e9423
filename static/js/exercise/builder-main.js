// exercise/builder-main.js — the builder's one script: it composes /exercise/new (builder.js).

import { mount } from "./builder.js";

mount(document);
