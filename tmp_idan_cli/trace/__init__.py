"""Trace: planning events, their JSON form and their rich rendering."""
