"""`uvcheck report`: a mission report as one self-contained HTML page (`page`), from the
answers and executions of the public API (`build`) and the exact forward distribution of
the optimal policy's induced chain (`forward`), drawn with plotly (`figures`)."""
