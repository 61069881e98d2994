# render: see issue tracker; targets added by the render module
