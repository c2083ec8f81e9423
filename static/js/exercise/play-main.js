// exercise/play-main.js — the play page's one script: it composes /exercise/play (play.js).

import { mount } from "./play.js";

mount(document);
