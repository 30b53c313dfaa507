"""The viser app: field editor, formation preview and live simulator view."""
