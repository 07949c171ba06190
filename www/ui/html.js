// The view library: Preact with htm's tagged templates (vendor/, no build
// step). Components write html`<div class=${x}>${child}</div>`; user text is
// always a child or attribute value, which Preact sets as text, never as HTML.

import { h, render, createContext } from "../vendor/preact.mjs";
import {
  useState,
  useEffect,
  useLayoutEffect,
  useMemo,
  useRef,
  useContext,
  useReducer,
} from "../vendor/preact-hooks.mjs";
import htm from "../vendor/htm.mjs";

export const html = htm.bind(h);
export { render, createContext, useState, useEffect, useLayoutEffect, useMemo, useRef, useContext, useReducer };
