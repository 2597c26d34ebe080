// One ring direction's arrivals into a PE's buffer bank: a migrating word waits in one of a
// few slots for its bank memory (row parity, column mod 3) to be free of the compositor's
// write-back, and each clock the first waiting word whose memory is free is written. A word
// carries its buffer address, so one held up does not hold up those behind it, as it would in
// a queue: the compositor writes back in step with the neighbour sending, row by row, and
// would otherwise meet the same memory again and again.
module arrival_slots #(
    parameter int SA = 12,
    parameter int SLOTS = 4,
    localparam int RA = SA + 4,
    localparam int Word = 5 * erp_formats_pkg::ACCUM_BITS
) (
    input  logic               ap_clk,
    input  logic               ap_rst_n,
    input  logic [RA+Word-1:0] in_data,  // the word's buffer address, then the word
    input  logic               in_valid,
    output logic               in_ready,  // a slot is empty
    input  logic [5:0]         free,      // the memories that may be written this clock
    output logic               write,
    output logic [RA-1:0]      write_address,
    output logic [Word-1:0]    write_data
);
  logic [RA+Word-1:0] slot[SLOTS];
  logic [SLOTS-1:0] held;  // packed: a simulator updates it as one word, not slot by slot
  function automatic logic [2:0] slot_memory(input logic [RA-1:0] a);
    slot_memory = (a[SA+2] ? 3'd3 : 3'd0) + 3'(a[SA+:2]);
  endfunction
  // The first held word whose memory is free; the first empty slot.
  logic [$clog2(SLOTS)-1:0] pick, empty;
  logic has_empty;
  always_comb begin
    write = 1'b0;
    pick = '0;
    has_empty = 1'b0;
    empty = '0;
    for (int s = SLOTS - 1; s >= 0; s--) begin
      if (held[s] && free[slot_memory(slot[s][Word+:RA])]) begin
        write = 1'b1;
        pick = $clog2(SLOTS)'(s);
      end
      if (!held[s]) begin
        has_empty = 1'b1;
        empty = $clog2(SLOTS)'(s);
      end
    end
  end
  assign in_ready = has_empty;
  assign write_address = slot[pick][Word+:RA];
  assign write_data = slot[pick][Word-1:0];
`ifndef SYNTHESIS
  // An arriving word lands only in an empty slot: one still held would be overwritten before
  // its memory was free, and its ray lost.
  always_ff @(posedge ap_clk) begin
    if (ap_rst_n && in_valid && in_ready) begin
      assert (!held[empty])
      else $error("a word arrived into slot %0d, which still holds one", empty);
    end
  end
`endif
  always_ff @(posedge ap_clk) begin
    if (in_valid && in_ready) slot[empty] <= in_data;
    if (!ap_rst_n) begin
      held <= '0;
    end else begin
      for (int s = 0; s < SLOTS; s++) begin
        if (write && pick == $clog2(SLOTS)'(s)) held[s] <= 1'b0;
        if (in_valid && in_ready && empty == $clog2(SLOTS)'(s)) held[s] <= 1'b1;
      end
    end
  end
endmodule
