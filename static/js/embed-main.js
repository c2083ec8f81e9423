// embed-main.js — the embed page's one script: it composes /embed (embed-page.js).

import { mount } from "./embed-page.js";

mount(document);
