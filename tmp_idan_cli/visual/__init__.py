"""Visual output: pictures, video, graph drawings and the HTML report of a run (issue 9)."""
