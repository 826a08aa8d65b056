# spd_tools: scene generators and file formats (issue 3)
