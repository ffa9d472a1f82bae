#!/usr/bin/env bash
# Re-renders the golden images on purpose: every test that compares one writes it, GL first
# (the shared NAME.png), then GLES (its own NAME_gles.png only where its picture differs beyond
# the test's tolerance); the browser tests compare against these and write none. Review `git diff tests/goldens`
# (the file tool shows PNGs) before committing: a golden is a claim that the picture is right.
exec "$(dirname "$0")/../teardrop" bless
